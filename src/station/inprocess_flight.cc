#include "station/inprocess_flight.h"

#include <cmath>

#include "link/clock.h"

namespace reckon::station {

InProcessFlight::InProcessFlight(sim::Simulation& sim, InProcessPassOptions options) : sim_(sim), o_(options) {
  frame_s_ = 1.0 / sim_.config().rates.display_hz;
  downlink_s_ = sim_.config().delays.downlink_s;
}

InProcessPassResult InProcessFlight::fly(std::uint64_t run_seed) {
  r_ = InProcessPassResult{};
  const double duration = sim_.samples() / static_cast<double>(sim_.config().rates.stick_hz);
  const auto frames = static_cast<std::size_t>(duration / frame_s_) + 2;
  r_.estimator_us.reserve(frames);
  r_.loop_late_s.reserve(frames);
  pass_duration_s_ = duration;
  if (o_.stick) r_.trim = o_.stick->trim_shot(0.0);  // Appendix C.4.2: the stick held at the start is trim
  start_wall_s_ = link::monotonic_s();
  r_.run = sim_.run(run_seed, nullptr, this);
  r_.aborted = o_.abort && o_.abort->load();
  r_.achieved_delay_s = sim_.additional_effective_s();
  return std::move(r_);
}

bool InProcessFlight::before_events(double t_s) {
  if (o_.stop && o_.stop->load(std::memory_order_relaxed)) return false;
  if (o_.abort && o_.abort->load(std::memory_order_relaxed)) return false;
  if (o_.realtime) {
    // The conductor's pause: the run waits and its clock moves on by the
    // time held, so the pass resumes where it stopped.
    if (o_.paused && o_.paused->load(std::memory_order_relaxed)) {
      const double held_from = link::monotonic_s();
      while (o_.paused->load(std::memory_order_relaxed) && !(o_.stop && o_.stop->load()) && !(o_.abort && o_.abort->load()))
        link::sleep_until_s(link::monotonic_s() + 0.01);
      start_wall_s_ += link::monotonic_s() - held_from;
    }
    const double due = start_wall_s_ + t_s;
    link::sleep_until_s(due);
    now_late_s_ = std::max(0.0, link::monotonic_s() - due);
  }
  return true;
}

double InProcessFlight::stick(double t_s, double model_stick) {
  // The input's time stamp, for the stick-to-display latency (a model's
  // stick is stamped when it is computed, as a device's when it is read).
  if (o_.realtime) stick_wall_s_ = link::monotonic_s();
  if (!o_.stick) return model_stick;
  if (o_.trim_request && o_.trim_request->exchange(false)) r_.trim = o_.stick->trim_shot(t_s);  // the conductor's T
  return o_.stick->sample(t_s).stick - r_.trim;
}

void InProcessFlight::on_frame(const sim::FrameRecord& f) {
  DisplayFrame d;
  d.pass = o_.pass;
  d.index = r_.frames++;
  d.t_s = f.t_s;
  d.due_wall_s = o_.realtime ? start_wall_s_ + f.t_s : 0.0;
  d.theta_T_rad = f.theta_T_rad;
  d.theta_D_rad = f.theta_D_rad;
  d.theta_pred_rad = f.theta_pred_rad;
  d.theta_shown_rad = f.theta_shown_rad;
  d.alpha_D_rad = f.alpha_D_rad;
  d.q_D_rad_s = f.q_D_rad_s;
  d.stick = f.stick;
  d.elevator_rad = f.elevator_rad;
  d.latency_s = f.data_age_s;
  d.horizon_s = f.horizon_s;
  d.estimator_us = f.compensator_s * 1e6;
  d.loop_late_s = now_late_s_;
  d.stick_wall_s = stick_wall_s_;
  d.stale = f.stale;
  d.link_lost = f.link_lost;
  d.show_predicted_bar = o_.show_predicted_bar;
  d.pass_duration_s = pass_duration_s_;
  if (f.link_lost) r_.link_lost_s += frame_s_;
  if (o_.realtime && now_late_s_ > frame_s_) ++r_.late_frames;
  r_.estimator_us.add(d.estimator_us);
  r_.loop_late_s.add(now_late_s_);
  if (o_.sink) o_.sink->on_frame(d);
  if (o_.record_frames_here && o_.recording) (void)o_.recording->record_frame(d, 0.0, o_.realtime && now_late_s_ > frame_s_);
}

void InProcessFlight::on_telemetry(double t_s, double alpha_rad, double q_rad_s, double theta_rad) {
  // The in-process downlink is the engine's fixed delay: the sample reaches
  // the station downlink_s after it was sent.
  if (o_.recording) (void)o_.recording->record_telemetry(t_s + downlink_s_, t_s, alpha_rad, q_rad_s, theta_rad);
}

}  // namespace reckon::station
