#include "station/station_run.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <exception>
#include <optional>
#include <thread>

#include "common/error.h"
#include "sim/random.h"
#include "station/inprocess_flight.h"
#include "station/pass_runner.h"
#include "station/pass_verdict.h"
#include "station/pilot_display.h"
#include "station/remote_flight.h"
#include "station/session_conduct.h"
#include "station/station_experiment.h"

namespace reckon::station {

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }


record::Task record_task(const std::string& t) { return record::parse_task("--task", t); }

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}
const std::atomic<bool>& interrupted() { return g_interrupted; }

RecordingPlan recording_plan(const StationOptions& o, const std::string& compensation, double planned_delay_s,
                             std::uint64_t seed, const nlohmann::json& settings) {
  RecordingPlan p;
  p.db = o.db;
  p.session.seed = seed & ((1ULL << 63) - 1);
  p.session.station_version = "reckon-station";
  p.session.settings_json = settings.dump();
  p.session.label = "reckon-station";
  p.pilot.number = o.pilot_number;
  p.pilot.experience_hours = o.pilot_experience_hours;
  p.test_point.number = o.test_point != 0 ? o.test_point : 1100 + 10 * o.pilot_number + 1;
  p.test_point.added_delay_s = planned_delay_s;
  p.test_point.compensation = compensation.empty() ? "none" : compensation;
  p.test_point.task = record_task(o.task);
  p.test_point.planned_order = 1;
  return p;
}

ConductorConfiguration conductor_configuration(const StationOptions& o, const sim::Experiment& e) {
  ConductorConfiguration c;
  c.aircraft = o.model_file.empty() ? e.aircraft_name : o.model_file;
  c.uav_endpoint = o.uav;
  c.compensator = e.compensator_spec;
  c.task = o.experiment_file.empty() ? o.task : e.config.task.name;
  c.planned_added_delay_s = e.config.delays.additional_effective_s(e.config.rates.display_hz);
  c.display_rate_hz = e.config.rates.display_hz;
  return c;
}

nlohmann::json settings_json(const StationOptions& o) {
  return {{"aircraft", o.uav.empty() ? (o.model_file.empty() ? o.aircraft : o.model_file) : ""},
          {"uav", o.uav},
          {"experiment", o.experiment_file},
          {"pilot", o.pilot.empty() ? "person" : o.pilot},
          {"task", o.task},
          {"delay_s", o.delay_s},
          {"compensator", o.compensator.empty() ? "none" : o.compensator},
          {"display_hz", o.display_hz},
          {"stick_hz", o.stick_hz},
          {"headless", o.headless},
          {"realtime", o.realtime || !o.headless || !o.uav.empty()},
          {"seed", o.seed}};
}

namespace {

StationSummary run_in_process(const StationOptions& o) {
  StationExperiment se = station_experiment(o);
  const sim::Experiment& e = se.experiment;
  sim::Simulation sim(e.config);
  const bool window = !o.headless;
  const bool realtime = window || o.realtime;

  StationSummary sum;
  sum.source = "in-process " + e.aircraft_name;
  sum.compensator = e.compensator_spec.empty() ? "none" : e.compensator_spec;
  sum.task = o.experiment_file.empty() ? o.task : e.config.task.name;
  sum.display_hz = e.config.rates.display_hz;
  sum.realtime = realtime;
  sum.planned_delay_s = e.config.delays.additional_s;
  sum.experiment_toml = se.toml;
  sum.db = o.db;

  std::optional<StationRecording> rec;
  if (!o.db.empty()) rec.emplace(recording_plan(o, e.compensator_spec, sum.planned_delay_s, e.seed, settings_json(o)));

  std::unique_ptr<StickInput> stick = make_person_stick(o, sum.warnings);
  std::unique_ptr<PilotDisplay> display = make_pilot_display(o, e, stick.get(), rec ? &*rec : nullptr);

  FramePipe pipe;
  LastFrame last(window ? &pipe : nullptr);
  StationControls controls;
  std::atomic<bool>& stop = controls.stop;
  std::atomic<bool>& abort_pass = controls.abort_pass;
  TimingSeries estimator_us, loop_late_ms;
  const bool show_bar = !e.compensator_spec.empty() && e.compensator_spec != "none";
  RatingHandover handover;
  const auto rater = make_dialog_rater(o, display.get(), rec ? &*rec : nullptr, handover, stop, &g_interrupted);

  auto fly_passes = [&] {
    for (int pass = 1, attempt = 1; pass <= o.passes && !stop && !g_interrupted; ++pass) {
      InProcessPassOptions po;
      po.realtime = realtime;
      po.pass = static_cast<int>(sum.passes.size()) + 1;  // the display counts flights: a re-fly is a new one
      po.stick = stick.get();
      po.sink = &last;
      po.recording = rec ? &*rec : nullptr;
      po.record_frames_here = !window;
      po.show_predicted_bar = show_bar;
      po.stop = &stop;
      po.abort = &abort_pass;
      po.paused = &controls.paused;
      po.trim_request = &controls.trim_request;
      if (rec) rec->begin_pass();
      InProcessFlight flight(sim, po);
      // Pass k flies run k-1 of `reckon simulate`'s single point.
      InProcessPassResult r = flight.fly(sim::derive_seed(e.seed, 0, static_cast<std::uint64_t>(pass - 1)));
      PassSummary ps = in_process_pass_summary(r, sum.planned_delay_s, e.config.delays.downlink_s);
      ps.pass_id = rec ? rec->pass() : 0;
      ps.completed = !(stop || g_interrupted || abort_pass);
      for (double v : r.estimator_us.values()) estimator_us.add(v);
      for (double v : r.loop_late_s.values()) loop_late_ms.add(v * 1e3);
      if (window) pipe.drain(5.0);  // the pass's last frames are drawn and recorded before it ends
      if (rec) record_pass_end(*rec, ps);
      sum.passes.push_back(ps);
      abort_pass = false;
      const AfterPass next = rate_pass(rater.get(), rec ? &*rec : nullptr, ps, attempt);
      if (next == AfterPass::stop) break;
      attempt = next == AfterPass::refly ? attempt + 1 : 1;
      if (next == AfterPass::refly) --pass;  // the same pass (and seed) again
    }
  };

  run_passes(o, display.get(), pipe, controls, fly_passes, last, sum);
  sum.estimator_us = estimator_us.summary();
  sum.loop_late_ms = loop_late_ms.summary();
  if (rec) {
    const auto st = rec->status();
    if (st.dropped_samples > 0 || st.dropped_telemetry > 0)
      sum.warnings.push_back("recorder dropped " + std::to_string(st.dropped_samples) + " frames and " +
                             std::to_string(st.dropped_telemetry) + " telemetry rows (ring full)");
    if (!st.last_error.empty()) sum.warnings.push_back("recorder: " + st.last_error);
  }
  return sum;
}

}  // namespace

StationSummary run_station(const StationOptions& options) {
  options.validate();
  if (!options.session.empty()) return run_session(options);
  if (options.source() == AircraftSource::uav) return run_remote(options);
  return run_in_process(options);
}

namespace {
nlohmann::json timing_json(const TimingSummary& t) {
  return {{"n", t.n}, {"median", t.median}, {"p99", t.p99}, {"max", t.max}, {"mean", t.mean}};
}
}  // namespace

nlohmann::json summary_json(const StationSummary& s) {
  nlohmann::json passes = nlohmann::json::array();
  double rmste = 0, rmsde = 0, achieved = 0, lost = 0;
  std::int64_t frames = 0, missed = 0;
  for (const PassSummary& p : s.passes) {
    passes.push_back({{"pass_id", p.pass_id},
                      {"rmste_deg", p.rmste_deg},
                      {"rmsde_deg", p.rmsde_deg},
                      {"percent_desired", p.percent_desired},
                      {"percent_adequate", p.percent_adequate},
                      {"pio", p.pio},
                      {"diverged", p.diverged},
                      {"frames", p.frames},
                      {"missed_frames", p.missed_frames},
                      {"planned_delay_s", p.planned_delay_s},
                      {"achieved_delay_s", p.achieved_delay_s},
                      {"measured_latency_s", p.measured_latency_s},
                      {"link_lost_s", p.link_lost_s},
                      {"completed", p.completed}});
    rmste += p.rmste_deg;
    rmsde += p.rmsde_deg;
    achieved += p.achieved_delay_s;
    lost += p.link_lost_s;
    frames += p.frames;
    missed += p.missed_frames;
  }
  const double n = s.passes.empty() ? 1.0 : static_cast<double>(s.passes.size());
  nlohmann::json j = {{"source", s.source},
                      {"compensator", s.compensator},
                      {"task", s.task},
                      {"display_hz", s.display_hz},
                      {"realtime", s.realtime},
                      {"passes", s.passes.size()},
                      {"rmste_deg", rmste / n},
                      {"rmsde_deg", rmsde / n},
                      {"frames", frames},
                      {"missed_frames", missed},
                      {"planned_delay_s", s.planned_delay_s},
                      {"achieved_delay_s", achieved / n},
                      {"link_lost_s", lost},
                      {"per_pass", passes},
                      {"estimator_us", timing_json(s.estimator_us)},
                      {"render_us", timing_json(s.render_us)},
                      {"stick_to_display_ms", timing_json(s.stick_to_display_ms)},
                      {"loop_late_ms", timing_json(s.loop_late_ms)},
                      {"warnings", s.warnings}};
  if (!s.db.empty()) j["db"] = s.db;
  if (!s.session_report.is_null()) j["session"] = s.session_report;
  if (!s.screenshot.empty()) j["screenshot"] = s.screenshot;
  if (!s.gl_renderer.empty()) j["gl_renderer"] = s.gl_renderer;
  if (!s.experiment_toml.empty()) j["experiment_toml"] = s.experiment_toml;
  if (s.source.rfind("uav", 0) == 0) {
    j["clock_offset_s"] = s.clock_offset_s;
    j["round_trip_s"] = s.round_trip_s;
    j["telemetry_received"] = s.telemetry_received;
    j["datagrams_garbage"] = s.datagrams_garbage;
  }
  return j;
}

}  // namespace reckon::station
