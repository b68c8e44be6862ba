#include "station/station_recording.h"

#include <cmath>

#include "record/session_reader.h"

namespace reckon::station {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}

StationRecording::StationRecording(RecordingPlan plan) : plan_(std::move(plan)) {
  recorder_ = std::make_unique<record::SessionRecorder>(plan_.db);
  bool has_pilot = false, has_point = false;
  if (recorder_->holds_session()) {
    const record::ResumeReport r = recorder_->resume();
    resumed_ = true;
    incomplete_marked_ = static_cast<int>(r.marked_incomplete.size());
    const record::SessionReader reader(plan_.db);
    for (const auto& p : reader.pilots()) has_pilot = has_pilot || p.number == plan_.pilot.number;
    for (const auto& p : reader.test_points()) has_point = has_point || p.number == plan_.test_point.number;
  } else {
    recorder_->begin_session(plan_.session);
  }
  if (!has_pilot) recorder_->add_pilot(plan_.pilot);
  if (!has_point) recorder_->add_test_point(plan_.test_point);
}

StationRecording::StationRecording(std::unique_ptr<record::SessionRecorder> recorder)
    : recorder_(std::move(recorder)) {}

record::PassId StationRecording::begin_pass(const std::string& test_point_label, int pilot_number) {
  pass_ = recorder_->begin_pass(test_point_label, pilot_number);
  return pass_;
}

record::PassId StationRecording::begin_pass() {
  pass_ = recorder_->begin_pass(plan_.test_point.number, plan_.pilot.number);
  return pass_;
}

bool StationRecording::record_frame(const DisplayFrame& f, double render_us, bool missed) {
  record::Sample s;
  s.t_s = f.t_s;
  s.theta_T_deg = f.theta_T_rad * kDeg;
  s.theta_D_deg = f.theta_D_rad * kDeg;
  s.theta_pred_deg = f.theta_pred_rad * kDeg;
  s.theta_pred_display_deg = f.theta_shown_rad * kDeg;
  s.stick = f.stick;
  s.elevator_deg = f.elevator_rad * kDeg;
  s.q_deg_s = f.q_D_rad_s * kDeg;
  s.alpha_deg = f.alpha_D_rad * kDeg;
  s.measured_latency_s = std::max(0.0, f.latency_s);
  s.estimator_us = f.estimator_us;
  s.render_us = render_us;
  s.missed_deadline = missed;
  return recorder_->record_sample(pass_, s);
}

bool StationRecording::record_telemetry(double arrival_t_s, double sender_time_s, double alpha_rad, double q_rad_s, double theta_rad) {
  record::TelemetryArrival a;
  a.arrival_t_s = arrival_t_s;
  a.sender_time_s = sender_time_s;
  a.alpha_deg = alpha_rad * kDeg;
  a.q_deg_s = q_rad_s * kDeg;
  a.theta_deg = theta_rad * kDeg;
  return recorder_->record_telemetry(pass_, a);
}

void StationRecording::end_pass(const record::PassMetrics& m) {
  recorder_->end_pass(pass_, m);
  pass_ = 0;
}

void StationRecording::void_pass(const std::string& reason) {
  recorder_->void_pass(pass_, reason);
  pass_ = 0;
}

void StationRecording::add_rating(record::PassId pass, int cooper_harper, int pio, const std::string& comment) {
  record::Rating r;
  r.pass = pass;
  r.cooper_harper = cooper_harper;
  r.pio = pio;
  r.comment = comment;
  recorder_->add_rating(r);
}

void StationRecording::void_pass(record::PassId pass, const std::string& reason) {
  recorder_->void_pass(pass, reason);
  if (pass == pass_) pass_ = 0;
}

void StationRecording::finish_pass(const record::PassMetrics& m) {
  if (std::isfinite(m.rmste_deg) && std::isfinite(m.rmsde_deg)) return end_pass(m);
  void_pass("diverged: RMSTE " + std::to_string(m.rmste_deg) + " deg (|theta| passed 90 deg or a value was not finite)");
}

void StationRecording::note(const std::string& kind, const std::string& text) {
  record::Event e;
  e.kind = kind;
  e.text = text;
  if (pass_ != 0) e.pass = pass_;
  recorder_->add_event(e);
}

}  // namespace reckon::station
