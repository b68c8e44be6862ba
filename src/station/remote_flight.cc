#include "station/remote_flight.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <thread>

#include "common/error.h"
#include "link/clock.h"
#include "link/clock_sync.h"
#include "link/frame.h"
#include "link/horizon_tracker.h"
#include "link/telemetry_receiver.h"
#include "link/typed_messages.h"
#include "link/udp.h"
#include "sim/delay_line.h"
#include "sim/metrics.h"
#include "sim/pilot.h"
#include "sim/random.h"
#include "station/frame_pipe.h"
#include "station/pass_runner.h"
#include "station/pass_verdict.h"
#include "station/pilot_display.h"
#include "station/station_experiment.h"
#include "station/station_recording.h"
#include "station/stick_input.h"

namespace reckon::station {

namespace {
constexpr double kDeg = 180.0 / M_PI;
constexpr std::uint32_t kAttitude = 30, kNamedValueFloat = 251, kTimeSync = 111;

struct Sample {
  double alpha_rad = 0, q_rad_s = 0, theta_rad = 0;
};

// A sample waiting out the added delay.
struct Held {
  double release_s, stamp_s, latency_s;
  Sample x;
};

// Interpolates a series (t ascending) at t; holds the ends.
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double at) {
  if (t.empty()) return 0.0;
  if (at <= t.front()) return v.front();
  if (at >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), at);
  const auto k = static_cast<std::size_t>(it - t.begin());
  const double w = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

class RemotePass {
 public:
  RemotePass(const StationOptions& o, const sim::Experiment& e, link::UdpSocket& sock, const link::Endpoint& vehicle,
             link::ClockSync& clock, StickInput* stick, FrameSink* sink, StationRecording* rec, bool record_here,
             const std::atomic<bool>& stop, const std::atomic<bool>& abort)
      : abort_(abort), o_(o), e_(e), sock_(sock), vehicle_(vehicle), clock_(clock), stick_(stick), sink_(sink), rec_(rec),
        record_here_(record_here), stop_(stop) {}

  PassSummary fly(int pass, StationSummary& sum, TimingSeries& estimator_us, TimingSeries& loop_late_ms);

 private:
  void receive();
  void on_attitude(const link::Attitude& a, double rx);
  void push_sample(double rx);
  void send_stick(double x_s);
  void release(double now);
  double pass_t(double wall) const { return wall - t0_; }

  const std::atomic<bool>& abort_;
  const StationOptions& o_;
  const sim::Experiment& e_;
  link::UdpSocket& sock_;
  link::Endpoint vehicle_;
  link::ClockSync& clock_;
  StickInput* stick_;
  FrameSink* sink_;
  StationRecording* rec_;
  bool record_here_;
  const std::atomic<bool>& stop_;

  link::FrameParser parser_;
  std::vector<std::uint8_t> rx_buf_ = std::vector<std::uint8_t>(link::kMaxDatagramBytes);
  std::uint8_t seq_ = 0;
  double t0_ = 0, added_s_ = 0, dt_tel_ = 0;
  std::optional<link::Attitude> pending_;
  double pending_rx_ = 0, alpha_rad_ = 0;
  std::deque<Held> held_;
  link::TelemetryReceiver<Sample> receiver_;
  link::HorizonTracker horizon_;
  std::unique_ptr<compensate::DiscreteCompensator> comp_;
  compensate::DisplayOutput out_;
  double last_stamp_ = -1, shown_ = 0, stick_now_ = 0;
  std::vector<double> stick_t_, stick_v_;        // the stick history (for the per-sample estimator input)
  std::vector<double> tel_t_, tel_theta_;        // the vehicle's pitch at its stamps (station clock, pass time)
  std::int64_t received_ = 0, released_ = 0;
  std::uint8_t vehicle_sysid_ = 1;  // from its ATTITUDE, once one came
  double latency_sum_ = 0, age_at_release_sum_ = 0;
};

void RemotePass::send_stick(double x_s) {
  link::ManualControl mc;
  // MANUAL_CONTROL x: forward stick positive, -1000..1000 (the pilot's aft-positive stick negated).
  mc.x = static_cast<std::int16_t>(std::lround(std::clamp(-x_s, -1.0, 1.0) * 1000.0));
  mc.target = vehicle_sysid_;
  link::Message m = link::to_message(mc);
  m.seq = seq_++;
  m.sysid = 255;  // a ground station
  m.compid = 190;  // MAV_COMP_ID_MISSIONPLANNER
  sock_.send_to(vehicle_, link::encode_frame(m));
}

void RemotePass::on_attitude(const link::Attitude& a, double rx) {
  if (pending_) push_sample(pending_rx_);  // no AOA came with it: the last angle of attack
  pending_ = a;
  pending_rx_ = rx;
}

void RemotePass::push_sample(double rx) {
  const link::Attitude a = *pending_;
  pending_.reset();
  const double sender_s = a.time_boot_ms / 1000.0;
  // Before the first TIMESYNC reply the stamp is taken as the arrival time.
  const double stamp = clock_.synced() ? clock_.boot_ms_to_local_s(a.time_boot_ms) : rx;
  const Sample x{alpha_rad_, a.pitchspeed, a.pitch};
  ++received_;
  if (rec_) (void)rec_->record_telemetry(std::max(0.0, pass_t(rx)), sender_s, x.alpha_rad, x.q_rad_s, x.theta_rad);
  held_.push_back({rx + added_s_, stamp, std::max(0.0, rx - stamp), x});
  tel_t_.push_back(pass_t(stamp));
  tel_theta_.push_back(x.theta_rad);
  if (tel_t_.size() > 1 && tel_t_[tel_t_.size() - 1] < tel_t_[tel_t_.size() - 2]) {  // reordered: keep sorted
    for (std::size_t k = tel_t_.size() - 1; k > 0 && tel_t_[k] < tel_t_[k - 1]; --k) {
      std::swap(tel_t_[k], tel_t_[k - 1]);
      std::swap(tel_theta_[k], tel_theta_[k - 1]);
    }
  }
}

void RemotePass::receive() {
  link::Message m("HEARTBEAT");
  while (auto d = sock_.receive(rx_buf_)) {
    parser_.feed_datagram(d->bytes);
    while (parser_.next(m)) {
      const std::uint32_t id = m.def->id;
      if (id == kAttitude) {
        vehicle_sysid_ = m.sysid;
        on_attitude(link::to_attitude(m), d->rx_time_s);
      } else if (id == kNamedValueFloat) {
        const link::NamedValueFloat v = link::to_named_value_float(m);
        if (v.name == link::kAngleOfAttackName) {
          alpha_rad_ = v.value;
          if (pending_ && pending_->time_boot_ms == v.time_boot_ms) push_sample(pending_rx_);
        }
      } else if (id == kTimeSync) {
        const link::TimeSync ts = link::to_timesync(m);
        if (ts.tc1 != 0) clock_.on_reply(ts, d->rx_time_s);
      }
    }
  }
}

// The samples whose added delay has passed go to the estimator, each at its
// own time stamp (a gap of missing samples first steps it stale).
void RemotePass::release(double now) {
  while (!held_.empty() && held_.front().release_s <= now) {
    const Held h = held_.front();
    held_.pop_front();
    if (!receiver_.on_arrival(h.stamp_s, h.release_s, h.x)) continue;  // overtaken: older than the newest
    latency_sum_ += h.latency_s;
    age_at_release_sum_ += now - h.stamp_s;
    ++released_;
    if (!comp_) continue;
    if (horizon_.follows_link()) comp_->set_horizon_s(horizon_.on_latency(h.latency_s));
    const double stick_at = interpolate(stick_t_, stick_v_, pass_t(h.release_s));
    if (last_stamp_ >= 0) {
      const int missing = std::min(100, static_cast<int>(std::floor((h.stamp_s - last_stamp_) / dt_tel_ - 0.5)));
      for (int k = 0; k < missing; ++k) {
        compensate::StationFrame stale{stick_at, 0, 0, 0, false};
        out_ = comp_->step(stale);
      }
    }
    last_stamp_ = h.stamp_s;
    out_ = comp_->step({stick_at, h.x.alpha_rad, h.x.q_rad_s, h.x.theta_rad, true});
  }
}

PassSummary RemotePass::fly(int pass, StationSummary& sum, TimingSeries& estimator_us, TimingSeries& loop_late_ms) {
  const sim::LoopConfig& c = e_.config;
  const double frame_s = 1.0 / c.rates.display_hz, dt_stick = 1.0 / c.rates.stick_hz;
  dt_tel_ = 1.0 / o_.telemetry_hz;
  added_s_ = c.delays.additional_effective_s(c.rates.display_hz);
  const double duration = c.duration_s > 0 ? c.duration_s : c.task.duration_s();
  receiver_ = link::TelemetryReceiver<Sample>(link::kDefaultLinkTimeout_s);
  link::HorizonOptions ho;
  ho.policy = link::HorizonPolicy::tracking;
  ho.fixed_horizon_s = added_s_;
  ho.buffered_delay_s = added_s_;
  ho.max_horizon_s = 2.0;
  horizon_ = link::HorizonTracker(ho);
  if (c.compensator.active()) {
    comp_ = c.compensator.make(dt_tel_, added_s_);
    if (comp_->horizon_adjustable()) comp_->allow_horizon_changes(ho.max_horizon_s);
    else {
      ho.policy = link::HorizonPolicy::fixed;  // lead/lag, velocity: fixed at design
      horizon_ = link::HorizonTracker(ho);
    }
    comp_->reset();
  }
  sim::Pilot pilot(c.pilot, dt_stick);
  pilot.reset(sim::derive_seed(e_.seed, 0, static_cast<std::uint64_t>(pass - 1)));
  const auto n_stick = static_cast<std::size_t>(std::floor(duration / dt_stick + 1e-9)) + 1;
  std::vector<double> t(n_stick), thT(n_stick), eD(n_stick), age(n_stick), hor(n_stick);
  stick_t_.clear();
  stick_v_.clear();
  stick_t_.reserve(n_stick);
  stick_v_.reserve(n_stick);
  tel_t_.clear();
  tel_theta_.clear();
  held_.clear();
  released_ = 0;
  latency_sum_ = age_at_release_sum_ = 0;
  last_stamp_ = -1;
  shown_ = 0;

  const double trim = stick_ ? stick_->trim_shot(0.0) : 0.0;
  t0_ = link::monotonic_s();
  std::size_t k_stick = 0;
  std::int64_t frame = 0, late = 0;
  double lost_s = 0, stick_wall = 0;
  const bool show_bar = c.compensator.active();
  while (k_stick < n_stick && !stop_ && !abort_ && !interrupted()) {
    const double next_stick = t0_ + static_cast<double>(k_stick) * dt_stick;
    const double next_frame = t0_ + static_cast<double>(frame) * frame_s;
    const double next = std::min(next_stick, next_frame);
    double now = link::monotonic_s();
    if (now < next) sock_.wait_readable_until(next);
    now = link::monotonic_s();
    receive();
    if (clock_.due(now)) {
      link::TimeSync request = clock_.make_request(now);
      request.target_system = vehicle_sysid_;  // the vehicle (reckon-uav answers requests addressed to it)
      request.target_component = 1;            // MAV_COMP_ID_AUTOPILOT1
      link::Message m = link::to_message(request);
      m.seq = seq_++;
      m.sysid = 255;
      m.compid = 190;
      sock_.send_to(vehicle_, link::encode_frame(m));
    }
    if (now >= next_frame) {
      const double t_frame = pass_t(next_frame);
      const double w0 = link::monotonic_s();
      release(now);
      const double estimator_s = link::monotonic_s() - w0;
      const auto f = receiver_.on_frame(now);
      const bool lost = receiver_.lost() || !receiver_.has_sample();
      const Sample x = receiver_.has_sample() ? receiver_.newest() : Sample{};
      if (!receiver_.lost()) shown_ = comp_ ? out_.theta_shown_rad : x.theta_rad;
      if (lost) lost_s += frame_s;
      DisplayFrame d;
      d.pass = pass;
      d.index = frame;
      d.t_s = t_frame;
      d.due_wall_s = next_frame;
      d.theta_T_rad = c.task.command_at(t_frame);
      d.theta_D_rad = x.theta_rad;
      d.theta_pred_rad = comp_ ? out_.theta_pred_rad : x.theta_rad;
      d.theta_shown_rad = shown_;
      d.alpha_D_rad = x.alpha_rad;
      d.q_D_rad_s = x.q_rad_s;
      d.stick = stick_now_;
      d.elevator_rad = -c.aircraft.stick_gain * stick_now_;  // commanded (the vehicle reports no elevator)
      d.latency_s = receiver_.has_sample() ? std::max(0.0, now - receiver_.newest_stamp_s()) : 0.0;
      d.horizon_s = comp_ ? horizon_.horizon_s() : 0.0;
      d.estimator_us = estimator_s * 1e6;
      d.loop_late_s = std::max(0.0, now - next_frame);
      d.stick_wall_s = stick_wall;
      d.stale = !f.fresh;
      d.link_lost = lost;
      d.show_predicted_bar = show_bar;
      d.pass_duration_s = duration;
      d.remote = true;
      if (clock_.synced()) {
        d.clock_offset_s = clock_.offset_s();
        d.round_trip_s = clock_.round_trip_s();
      }
      d.telemetry_received = received_;
      d.garbage_dropped = static_cast<std::int64_t>(parser_.dropped().bad_crc + parser_.dropped().truncated +
                                                    parser_.dropped().bad_flags);
      d.link_losses = receiver_.losses();
      estimator_us.add(d.estimator_us);
      loop_late_ms.add(d.loop_late_s * 1e3);
      if (d.loop_late_s > frame_s) ++late;
      if (sink_) sink_->on_frame(d);
      if (record_here_ && rec_) (void)rec_->record_frame(d, 0.0, d.loop_late_s > frame_s);
      ++frame;
    }
    if (now >= next_stick) {
      const double ts = pass_t(next_stick);
      const double cmd = c.task.command_at(ts);
      double x_s;
      if (stick_) x_s = stick_->sample(ts).stick - trim;
      else x_s = pilot.step(cmd - shown_);
      stick_wall = link::monotonic_s();
      stick_now_ = x_s;
      send_stick(x_s);
      stick_t_.push_back(ts);
      stick_v_.push_back(x_s);
      t[k_stick] = ts;
      thT[k_stick] = cmd;
      eD[k_stick] = cmd - shown_;
      age[k_stick] = receiver_.has_sample() ? now - receiver_.newest_stamp_s() : 0.0;
      hor[k_stick] = comp_ ? horizon_.horizon_s() : 0.0;
      ++k_stick;
    }
  }
  // RMSTE against the vehicle's own pitch history, shifted by the delay not compensated.
  const std::size_t n = k_stick;
  const double uplink_s = clock_.synced() ? clock_.round_trip_s() / 2 : 0.0;
  std::vector<double> eT(n), th(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double lag = uplink_s + std::max(0.0, age[k] - hor[k]);
    eT[k] = thT[k] - interpolate(tel_t_, tel_theta_, t[k] - lag);
    th[k] = interpolate(tel_t_, tel_theta_, t[k]);
  }
  std::vector<sim::StepInfo> steps;
  for (const auto& s : c.task.steps()) steps.push_back({s.t_s, s.from_rad, s.to_rad});
  const sim::RunMetrics m = sim::compute_metrics(t, thT, eT, eD, th, steps, c.metrics, static_cast<int>(n));
  PassSummary ps;
  ps.pass_id = rec_ ? rec_->pass() : 0;
  ps.rmste_deg = m.rmste_rad * kDeg;
  ps.rmsde_deg = m.rmsde_rad * kDeg;
  ps.percent_desired = m.pct_desired;
  ps.percent_adequate = m.pct_adequate;
  ps.pio = m.pio;
  ps.diverged = m.diverged;
  ps.frames = frame;
  ps.missed_frames = late;
  ps.planned_delay_s = c.delays.additional_s;
  // Table F.3's tau_d,true: the delay of the data when the display took it
  // (the link's latency + the buffered frames + the wait for a frame),
  // beside the link's latency alone.
  ps.achieved_delay_s = released_ > 0 ? age_at_release_sum_ / static_cast<double>(released_) : 0.0;
  ps.measured_latency_s = released_ > 0 ? latency_sum_ / static_cast<double>(released_) : 0.0;
  ps.link_lost_s = lost_s;
  ps.completed = k_stick >= n_stick;
  sum.telemetry_received += received_;
  const link::DropCounts& dc = parser_.dropped();
  sum.datagrams_garbage += static_cast<std::int64_t>(dc.bad_crc + dc.truncated + dc.bad_flags);
  return ps;
}

}  // namespace

StationSummary run_remote(const StationOptions& o) {
  StationExperiment se = station_experiment(o);  // the aircraft names the predictor's model and the pilot's analysis
  const sim::Experiment& e = se.experiment;
  const link::Endpoint vehicle = link::parse_endpoint("--uav", o.uav);
  link::UdpSocket sock("--port", "0.0.0.0", static_cast<std::uint16_t>(o.port));
  link::ClockSync clock;
  const bool window = !o.headless;

  StationSummary sum;
  sum.source = "uav " + o.uav;
  sum.compensator = e.compensator_spec.empty() ? "none" : e.compensator_spec;
  sum.task = o.task;
  sum.display_hz = e.config.rates.display_hz;
  sum.realtime = true;
  sum.planned_delay_s = e.config.delays.additional_s;
  sum.db = o.db;

  std::optional<StationRecording> rec;
  if (!o.db.empty()) rec.emplace(recording_plan(o, e.compensator_spec, sum.planned_delay_s, e.seed, settings_json(o)));
  std::unique_ptr<StickInput> stick = make_person_stick(o, sum.warnings);
  std::unique_ptr<PilotDisplay> display = make_pilot_display(o, e, stick.get(), rec ? &*rec : nullptr);
  FramePipe pipe;
  StationControls controls;  // a remote vehicle flies on: no pause, the trim is taken at each pass's start
  std::atomic<bool>& stop = controls.stop;
  std::atomic<bool>& abort_pass = controls.abort_pass;
  TimingSeries estimator_us, loop_late_ms;
  estimator_us.reserve(1 << 16);
  loop_late_ms.reserve(1 << 16);
  LastFrame last(window ? &pipe : nullptr);

  RatingHandover handover;
  const auto rater = make_dialog_rater(o, display.get(), rec ? &*rec : nullptr, handover, stop, &interrupted());
  auto fly = [&] {
    for (int pass = 1, attempt = 1; pass <= o.passes && !stop && !interrupted(); ++pass) {
      if (rec) rec->begin_pass();
      RemotePass rp(o, e, sock, vehicle, clock, stick.get(), &last, rec ? &*rec : nullptr, !window, stop, abort_pass);
      PassSummary ps = rp.fly(static_cast<int>(sum.passes.size()) + 1, sum, estimator_us, loop_late_ms);
      if (window) pipe.drain(5.0);  // the pass's last frames are drawn and recorded before it ends
      if (rec) record_pass_end(*rec, ps);
      sum.passes.push_back(ps);
      abort_pass = false;
      const AfterPass next = rate_pass(rater.get(), rec ? &*rec : nullptr, ps, attempt);
      if (next == AfterPass::stop) break;
      attempt = next == AfterPass::refly ? attempt + 1 : 1;
      if (next == AfterPass::refly) --pass;  // the same pass again
    }
  };
  run_passes(o, display.get(), pipe, controls, fly, last, sum);
  sum.estimator_us = estimator_us.summary();
  sum.loop_late_ms = loop_late_ms.summary();
  if (clock.synced()) {
    sum.clock_offset_s = clock.offset_s();
    sum.round_trip_s = clock.round_trip_s();
  } else {
    sum.warnings.push_back("no TIMESYNC reply from " + o.uav + ": latency measured from arrival times only");
  }
  if (sum.telemetry_received == 0)
    sum.warnings.push_back("no telemetry received on port " + std::to_string(o.port) + " from " + o.uav);
  return sum;
}

}  // namespace reckon::station
