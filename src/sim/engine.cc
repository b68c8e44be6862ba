#include "sim/engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>

#include "common/error.h"
#include "common/limits.h"

namespace reckon::sim {

void Rates::validate() const {
  auto check = [](int v, const char* f) {
    if (v <= 0 || v > 10000) throw InputError(f, std::to_string(v), "must be an integer in 1..10000 Hz");
  };
  check(stick_hz, "rates.stick_hz");
  check(telemetry_hz, "rates.telemetry_hz");
  check(display_hz, "rates.display_hz");
  check(plant_hz, "rates.plant_hz");
}

double Delays::additional_effective_s(int display_hz) const {
  if (mode == AdditionalDelayMode::interpolated) return additional_s;
  const double frame = 1.0 / display_hz;
  return frames_for_delay(additional_s, frame) * frame;
}

void Delays::validate() const {
  auto check = [](double v, const char* f) {
    check_range(f, v, limits::delay_s);
  };
  check(uplink_s, "delays.uplink_s");
  check(downlink_s, "delays.downlink_s");
  check(additional_s, "delays.additional_s");
}

void LoopConfig::validate() const {
  aircraft.validate();
  plant.validate();
  rates.validate();
  delays.validate();
  if (!open_loop) pilot.validate();
  if (input) {
    RECKON_DEMAND(open_loop, "an identification input flies open loop");
    input->validate();
    if (!(aircraft.stick_gain != 0.0) || !std::isfinite(aircraft.stick_gain))
      throw InputError("input", aircraft.name, "the aircraft's stick gain is 0: no stick commands the elevator");
  }
  task.validate();
  turbulence.validate();
  gust.validate();
  metrics.validate();
  // 0 takes the task's own length; either way one pass has the documented
  // bound, which keeps a pass's buffers within memory.
  if (duration_s != 0.0) check_range("duration_s", duration_s, limits::duration_s);
  else check_range("task duration_s", task.duration_s(), limits::duration_s);
  link.validate();
  if (link.active() && delays.mode == AdditionalDelayMode::frames)
    throw InputError("delays.mode", "frames", "a time-varying link (delay schedule or dropouts) needs mode = interpolated");
}

void TimeHistory::resize(std::size_t n) {
  for (auto* v : {&t, &theta_T, &theta_D, &theta_shown, &stick, &elevator, &gust, &theta, &alpha, &q, &nz, &horizon_s, &data_age_s, &link_lost})
    v->assign(n, 0.0);
}

namespace {
std::vector<int> schedule_gaps(int tick_hz, const std::vector<int>& divs, std::vector<int>& events) {
  std::set<int> ticks;
  for (int d : divs)
    for (int k = 0; k < tick_hz; k += d) ticks.insert(k);
  events.assign(ticks.begin(), ticks.end());
  std::vector<int> gaps(events.size());
  for (std::size_t i = 0; i < events.size(); ++i)
    gaps[i] = (i + 1 < events.size() ? events[i + 1] : tick_hz) - events[i];
  return gaps;
}
}  // namespace

Simulation::Simulation(const LoopConfig& config)
    : config_(config),
      plant_([&]() -> Plant {
        config.validate();
        build_schedule();
        std::vector<int> distinct(gaps_.begin(), gaps_.end());
        return Plant(config.aircraft, config.plant, 1.0 / tick_hz_, distinct);
      }()) {
  for (int g : gaps_) gap_steps_.push_back(plant_.prepared_index(g));
  const Rates& r = config_.rates;
  const double dt_stick = 1.0 / r.stick_hz, frame = 1.0 / r.display_hz;
  if (!config_.open_loop) pilot_ = Pilot(config_.pilot, dt_stick);
  turbulence_ = DiscreteTurbulence(config_.turbulence, config_.aircraft.flight_condition.airspeed_m_s, 1.0 / r.plant_hz);
  forcing_ = DiscreteForcing(config_.task.forcing_bandwidth_rad_s, config_.task.forcing_sigma_rad, dt_stick);
  const Delays& d = config_.delays;
  additional_eff_s_ = d.additional_effective_s(r.display_hz);
  total_delay_s_ = d.uplink_s + d.downlink_s + additional_eff_s_;
  frames_ = d.mode == AdditionalDelayMode::frames ? frames_for_delay(d.additional_s, frame) : 0;
  const double duration = config_.duration_s > 0 ? config_.duration_s : config_.task.duration_s();
  if (!(duration > 0)) throw InputError("duration_s", format_number(duration), "must be > 0 (task is empty)");
  build_link(duration);
  build_compensator();
  build_delay_lines();
  tabulate_task(duration);
}

// One integer tick clock at the least common multiple of the rates; the
// event ticks of one second, what happens at each, and the gaps between.
void Simulation::build_schedule() {
  const Rates& r = config_.rates;
  long long l = std::lcm(std::lcm(static_cast<long long>(r.stick_hz), static_cast<long long>(r.telemetry_hz)),
                         std::lcm(static_cast<long long>(r.display_hz), static_cast<long long>(r.plant_hz)));
  if (l > 200000) throw InputError("rates", std::to_string(l) + " Hz common clock", "rates have too large a common multiple");
  tick_hz_ = static_cast<int>(l);
  div_stick_ = tick_hz_ / r.stick_hz;
  div_tel_ = tick_hz_ / r.telemetry_hz;
  div_disp_ = tick_hz_ / r.display_hz;
  div_plant_ = tick_hz_ / r.plant_hz;
  gaps_ = schedule_gaps(tick_hz_, {div_stick_, div_tel_, div_disp_, div_plant_}, event_ticks_);
  for (int p : event_ticks_)
    event_flags_.push_back(static_cast<unsigned char>((p % div_tel_ == 0 ? 1 : 0) | (p % div_disp_ == 0 ? 2 : 0) |
                                                      (p % div_stick_ == 0 ? 4 : 0) | (p % div_plant_ == 0 ? 8 : 0)));
}

// The active link: the fixed horizon, how long the downlink and the RMSTE
// history must reach back, the in-flight ring, the receiver and the tracker.
void Simulation::build_link(double duration) {
  const Delays& d = config_.delays;
  const LinkConditions& L = config_.link;
  const double frame = 1.0 / config_.rates.display_hz, dt_tel = 1.0 / config_.rates.telemetry_hz;
  link_ = L.active();
  down_cont_s_ = d.downlink_s + (d.mode == AdditionalDelayMode::interpolated ? d.additional_s : 0.0);
  hist_max_s_ = total_delay_s_;
  if (!link_) return;
  const double peak = L.added_delay ? L.added_delay->max_s() : d.additional_s;
  fixed_horizon_s_ = !std::isnan(L.fixed_horizon_s) ? L.fixed_horizon_s
                     : !L.added_delay               ? d.additional_s
                                                    : L.added_delay->mean_s(0.0, duration);
  if (std::isnan(L.fixed_horizon_s)) fixed_horizon_s_ += L.horizon_offset_s;
  if (fixed_horizon_s_ < 0 || fixed_horizon_s_ > L.max_horizon_s)
    throw InputError("link.horizon_offset_s", format_number(L.horizon_offset_s),
                     "puts the fixed horizon at " + format_number(fixed_horizon_s_) + " s, outside [0, max_horizon_s]");
  if (L.added_delay) added_ = link::DelayProfile::Cursor(*L.added_delay, duration);
  // The newest arrived sample is at most the peak delay plus a frame old
  // when it is read; the RMSTE history must reach back over the longest
  // silence as well.
  down_cont_s_ = d.downlink_s + peak + frame;
  double longest = 0;
  for (const Interval& g : L.dropouts) longest = std::max(longest, g.end_s - g.start_s);
  hist_max_s_ = d.uplink_s + down_cont_s_ + longest + L.link_timeout_s + 1.0;
  std::size_t cap = 4;
  while (static_cast<double>(cap) < (down_cont_s_ + frame) / dt_tel + 8) cap *= 2;
  in_flight_.assign(cap, InFlight{0, 0, {}});
  flight_mask_ = cap - 1;
  receiver_ = link::TelemetryReceiver<Telemetry>(L.link_timeout_s);
  link::HorizonOptions ho;
  ho.policy = L.horizon;
  ho.fixed_horizon_s = fixed_horizon_s_;
  ho.offset_s = L.horizon_offset_s;
  ho.known_latency_s = d.downlink_s;  // the fixed downlink part is not the predictor's to compensate
  ho.gain = L.tracking_gain;
  ho.max_horizon_s = L.max_horizon_s;
  horizon_ = link::HorizonTracker(ho);
}

void Simulation::build_compensator() {
  if (!config_.compensator.active()) return;
  const double built_for = link_ ? fixed_horizon_s_ : additional_eff_s_;
  compensator_ = config_.compensator.make(1.0 / config_.rates.display_hz, built_for);
  shift_s_ = config_.compensator.compensated_delay_s ? config_.compensator.compensated_delay_s(built_for) : 0.0;
  if (link_ && horizon_.follows_link()) compensator_->allow_horizon_changes(config_.link.max_horizon_s);
}

void Simulation::build_delay_lines() {
  const Rates& r = config_.rates;
  const double dt_stick = 1.0 / r.stick_hz, dt_tel = 1.0 / r.telemetry_hz;
  const Delays& d = config_.delays;
  uplink_ = DelayLine(dt_stick, d.uplink_s + 2 * dt_stick, 0.0, 0.0, d.interpolation);
  down_alpha_ = DelayLine(dt_tel, down_cont_s_ + 2 * dt_tel, 0.0, 0.0, d.interpolation);
  down_q_ = down_alpha_;
  down_theta_ = down_alpha_;
  theta_hist_ = DelayLine(dt_stick, hist_max_s_ + 2 * dt_stick, 0.0, 0.0, DelayInterpolation::linear);
  frame_alpha_ = FrameDelay(frames_);
  frame_q_ = FrameDelay(frames_);
  frame_theta_ = FrameDelay(frames_);
}

// The task's command and the discrete gust are deterministic: looked up
// once here, not per run.
void Simulation::tabulate_task(double duration) {
  const int stick_hz = config_.rates.stick_hz;
  n_samples_ = static_cast<int>(std::floor(duration * stick_hz + 1e-9)) + 1;
  for (const Task::StepEvent& s : config_.task.steps()) steps_.push_back({s.t_s, s.from_rad, s.to_rad});
  for (auto* v : {&t_, &thT_, &eT_, &eD_, &th_}) v->assign(static_cast<std::size_t>(n_samples_), 0.0);
  // The stick sample k falls on tick k * div_stick_, the same time run() computes.
  command_.resize(static_cast<std::size_t>(n_samples_));
  const double inv_tick = 1.0 / tick_hz_;
  for (int k = 0; k < n_samples_; ++k)
    command_[static_cast<std::size_t>(k)] =
        config_.task.command_at(static_cast<double>(static_cast<long long>(k) * div_stick_) * inv_tick);
  // Plant-input event j falls on tick j * div_plant_; the run stops at the
  // last stick sample, before that tick's plant event.
  const long long last_tick = static_cast<long long>(n_samples_ - 1) * div_stick_;
  gust_.resize(static_cast<std::size_t>(last_tick / div_plant_ + 2));
  for (std::size_t j = 0; j < gust_.size(); ++j)
    gust_[j] = config_.gust.value(static_cast<double>(static_cast<long long>(j) * div_plant_) * inv_tick);
}

namespace {
// The latency-measurement noise stream (the `c` of derive_seed), apart from
// the purposes in random.h so that adding it changed no other stream.
constexpr std::uint64_t kLatencyStream = 101;

bool in_dropout(const std::vector<Interval>& gaps, double t) {
  for (const Interval& g : gaps)
    if (t >= g.start_s && t < g.end_s) return true;
  return false;
}
}  // namespace

struct Simulation::RunState {
  explicit RunState(std::uint64_t run_seed)
      : seed(run_seed),
        turb(derive_seed(run_seed, static_cast<std::uint64_t>(Stream::turbulence))),
        sensor(derive_seed(run_seed, static_cast<std::uint64_t>(Stream::sensor))),
        task(derive_seed(run_seed, static_cast<std::uint64_t>(Stream::task))),
        latency(derive_seed(run_seed, kLatencyStream)) {}
  std::uint64_t seed;
  Rng turb, sensor, task, latency;
  TimeHistory* history = nullptr;
  double stick_hold = 0, shown_hold = 0, thD_hold = 0, gust_now = 0, thT_hold = 0;
  int samples_done = 0;  // stick samples flown (all of them unless an observer ends the run)
  std::size_t plant_events = 0;
  double first_age = 0;  // the age assumed before the first sample arrives
  // Link statistics (LinkRunStats).
  double lost_s = 0, horizon_sum = 0, horizon_err2 = 0, base_err2 = 0;
  int horizon_frames = 0, base_n = 0;  // frames after the first sample arrived; baseline samples
};

RunResult Simulation::run(std::uint64_t seed, TimeHistory* h, RunObserver* observer) {
  RunState s(seed);
  observer_ = observer;
  begin_run(s, h);
  const double inv_tick = 1.0 / tick_hz_;
  const std::size_t n_events = event_ticks_.size();
  long long second = 0;
  std::size_t ei = 0;
  int i = 0;
  // Events at one tick run in the order telemetry, display, stick, plant input.
  for (;;) {
    const unsigned flags = event_flags_[ei];
    const double t = static_cast<double>(second * tick_hz_ + event_ticks_[ei]) * inv_tick;
    if (observer_ && !observer_->before_events(t)) break;
    if (flags & 1u) on_telemetry(s, t);
    if (flags & 2u) on_display(s, t);
    if ((flags & 4u) && !on_stick(s, t, i++)) {
      // The last sample: its n_z with the inputs this tick would have set.
      if (s.history) {
        const PlantInput in = (flags & 8u) ? plant_input_at(s, t) : PlantInput{0, 0};
        s.history->nz[static_cast<std::size_t>(i - 1)] =
            (flags & 8u) ? plant_.normal_load_factor_g(plant_.limited_elevator(in.elevator_cmd_rad),
                                                       in.gust_m_s / plant_.airspeed_m_s())
                         : plant_.normal_load_factor_g();
      }
      break;
    }
    if (flags & 8u) on_plant_input(s, t);
    if ((flags & 4u) && s.history) s.history->nz[static_cast<std::size_t>(i - 1)] = plant_.normal_load_factor_g();
    plant_.advance_prepared(gap_steps_[ei]);
    if (++ei == n_events) {
      ei = 0;
      ++second;
    }
  }
  observer_ = nullptr;
  return finish_run(s);
}

void Simulation::begin_run(RunState& s, TimeHistory* h) {
  s.history = h;
  if (h) h->resize(static_cast<std::size_t>(n_samples_));
  plant_.reset();
  forcing_.reset(s.task);
  if (!config_.open_loop) pilot_.reset(derive_seed(s.seed, static_cast<std::uint64_t>(Stream::pilot_remnant)));
  turbulence_.reset(s.turb);
  if (compensator_) compensator_->reset();
  uplink_.reset(0.0);
  down_alpha_.reset(0.0);
  down_q_.reset(0.0);
  down_theta_.reset(0.0);
  if (link_) theta_hist_.reset(0.0);  // without a link RMSTE reads th_ after the run
  frame_alpha_.reset(0.0);
  frame_q_.reset(0.0);
  frame_theta_.reset(0.0);
  const Delays& d = config_.delays;
  s.first_age = d.downlink_s + d.additional_s;
  if (link_) {
    added_.reset();
    if (config_.link.added_delay) s.first_age = d.downlink_s + added_.at(0.0);
    flight_head_ = flight_n_ = 0;
    receiver_.reset();
    horizon_.reset();
  }
}

// Telemetry (130 Hz): sampled with sensor noise into the downlink: the
// delay lines of the fixed-delay loop, or the emulated link.
void Simulation::on_telemetry(RunState& s, double t) {
  double m[3];
  plant_.measure(s.sensor, m);
  if (observer_) observer_->on_telemetry(t, m[0], m[1], m[2]);
  if (!link_) {
    down_alpha_.push(m[0]);
    down_q_.push(m[1]);
    down_theta_.push(m[2]);
    return;
  }
  // Sent now, arrives after the downlink delay of this moment; lost if it
  // arrives inside a dropout.
  const Delays& d = config_.delays;
  const double arrives = t + d.downlink_s + (config_.link.added_delay ? added_.at(t) : d.additional_s);
  if (!in_dropout(config_.link.dropouts, arrives) && flight_n_ <= flight_mask_) {
    in_flight_[(flight_head_ + flight_n_) & flight_mask_] = {t, arrives, {m[0], m[1], m[2]}};
    ++flight_n_;
  }
}

void Simulation::on_display(RunState& s, double t) {
  if (link_) show_received_telemetry(s, t);
  else show_delayed_telemetry(s, t);
}

// Display (30 Hz), fixed delay: the telemetry downlink_s (+ the
// interpolated additional delay) old, through N buffered frames.
void Simulation::show_delayed_telemetry(RunState& s, double t) {
  const Delays& d = config_.delays;
  const double down_read = d.downlink_s + (d.mode == AdditionalDelayMode::interpolated ? d.additional_s : 0.0);
  const GridPoint at = down_alpha_.locate(t - down_read);  // the three lines share one grid
  double a = down_alpha_.value(at), q = down_q_.value(at), th = down_theta_.value(at);
  if (frames_ > 0) {
    a = frame_alpha_.step(a);
    q = frame_q_.step(q);
    th = frame_theta_.step(th);
  }
  s.thD_hold = th;
  s.shown_hold = compensator_ ? compensate_frame({s.stick_hold, a, q, th}) : th;
  if (observer_) report_frame(s, t, a, q, false);
}

// Display (30 Hz), active link: the receiver's newest sample; its latency
// to the horizon tracker; stale frames held, a lost link frozen.
void Simulation::show_received_telemetry(RunState& s, double t) {
  deliver_arrivals(t);
  const auto frame = receiver_.on_frame(t);
  if (receiver_.lost()) s.lost_s += 1.0 / config_.rates.display_hz;
  if (frame.fresh) follow_link_latency(s, t);
  score_horizon(s, t);
  const Telemetry held = receiver_.has_sample() ? receiver_.newest() : Telemetry{};
  s.thD_hold = held.theta_rad;
  const double out = compensator_ ? compensate_frame({s.stick_hold, held.alpha_rad, held.q_rad_s, held.theta_rad, frame.fresh})
                                  : held.theta_rad;
  if (!receiver_.lost()) s.shown_hold = out;  // link lost: the display freezes on the last good picture
  if (observer_) report_frame(s, t, held.alpha_rad, held.q_rad_s, !frame.fresh);
}

// The samples arrived by t go to the receiver (which keeps the newest by
// time stamp); the rest stay in flight, in order.
void Simulation::deliver_arrivals(double t) {
  std::size_t keep = 0;
  for (std::size_t k = 0; k < flight_n_; ++k) {
    const InFlight f = in_flight_[(flight_head_ + k) & flight_mask_];
    if (f.arrives_s <= t) receiver_.on_arrival(f.sent_s, f.arrives_s, f.sample);
    else in_flight_[(flight_head_ + keep++) & flight_mask_] = f;
  }
  flight_n_ = keep;
}

// A fresh frame: the shown sample's latency to the horizon tracker, and the
// new horizon to the predictor. Tracking measures it as the station does:
// display time minus its time stamp (resolution-limited), plus noise;
// oracle takes the true age.
void Simulation::follow_link_latency(RunState& s, double t) {
  if (!compensator_ || !horizon_.follows_link()) return;
  const LinkConditions& L = config_.link;
  const double sent = receiver_.newest_stamp_s();
  double latency;
  if (L.horizon == HorizonPolicy::tracking) {
    const double res = L.stamp_resolution_s;
    const double stamp = res > 0 ? std::floor(sent / res + 1e-9) * res : sent;
    latency = t - stamp + L.latency_noise_s * s.latency.normal();
  } else {
    latency = receiver_.age_s(t);
  }
  compensator_->set_horizon_s(horizon_.on_latency(latency));
}

// The horizon against the age of the shown sample, over the frames after
// the first arrival (LinkRunStats).
void Simulation::score_horizon(RunState& s, double t) {
  if (!receiver_.has_sample()) return;
  const LinkConditions& L = config_.link;
  const double horizon = horizon_now();
  s.horizon_sum += horizon;
  const double miss = horizon - L.horizon_offset_s - (receiver_.age_s(t) - config_.delays.downlink_s);
  s.horizon_err2 += miss * miss;
  ++s.horizon_frames;
}

double Simulation::compensate_frame(const compensate::StationFrame& frame) {
  if (!observer_) {
    last_output_ = compensator_->step(frame);
    return last_output_.theta_shown_rad;
  }
  // An observed run times the step: the station's estimator-and-predictor time.
  const auto t0 = std::chrono::steady_clock::now();
  last_output_ = compensator_->step(frame);
  compensator_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return last_output_.theta_shown_rad;
}

void Simulation::report_frame(RunState& s, double t, double alpha, double q, bool stale) {
  FrameRecord f;
  f.t_s = t;
  f.theta_T_rad = s.thT_hold;
  f.theta_D_rad = s.thD_hold;
  f.theta_pred_rad = compensator_ ? last_output_.theta_pred_rad : s.thD_hold;
  f.theta_shown_rad = s.shown_hold;
  f.alpha_D_rad = alpha;
  f.q_D_rad_s = q;
  f.stick = s.stick_hold;
  f.elevator_rad = plant_.elevator_rad();
  f.theta_rad = plant_.theta();
  f.horizon_s = link_ ? horizon_now() : shift_s_;
  const Delays& d = config_.delays;
  f.data_age_s = !link_ ? d.downlink_s + additional_eff_s_ : receiver_.has_sample() ? receiver_.age_s(t) : s.first_age;
  f.compensator_s = compensator_ ? compensator_s_ : 0.0;
  f.stale = stale;
  f.link_lost = link_ && receiver_.lost();
  observer_->on_frame(f);
}

// Stick (120 Hz): the pilot (or the open-loop stick) on the error shown;
// the stick into the uplink; the sample's errors and history.
bool Simulation::on_stick(RunState& s, double t, int i) {
  TimeHistory* h = s.history;
  const double thT = command_[static_cast<std::size_t>(i)] + forcing_.next(s.task);
  const double model_stick = config_.input ? input_stick(*config_.input, config_.aircraft.stick_gain, t)
                             : config_.open_loop ? config_.pilot.gain * thT
                                                 : pilot_.step(thT - s.shown_hold);
  double stick = observer_ ? observer_->stick(t, model_stick) : model_stick;
  if (config_.input) stick = model_stick;  // the input flies open loop, whoever holds the stick
  s.stick_hold = stick;
  s.thT_hold = thT;
  s.samples_done = i + 1;
  uplink_.push(stick);
  const double theta = plant_.theta();
  const auto k = static_cast<std::size_t>(i);
  const Delays& d = config_.delays;
  double age = 0;
  if (link_) {
    theta_hist_.push(theta);
    // The delay left between the aircraft and the display now.
    age = receiver_.has_sample() ? receiver_.age_s(t) : s.first_age;
    const double lag_now = std::clamp(d.uplink_s + age - horizon_now(), 0.0, hist_max_s_);
    eT_[k] = thT - theta_hist_.value_at(t - lag_now);
    if (t >= config_.metrics.start_s) {
      const double e = thT - theta_hist_.value_at(t - (d.uplink_s + d.downlink_s));
      s.base_err2 += e * e;
      ++s.base_n;
    }
  }
  t_[k] = t;
  thT_[k] = thT;
  eD_[k] = thT - s.shown_hold;
  th_[k] = theta;
  if (h) {
    h->t[k] = t;
    h->theta_T[k] = thT;
    h->theta_D[k] = s.thD_hold;
    h->theta_shown[k] = s.shown_hold;
    h->stick[k] = stick;
    h->elevator[k] = plant_.elevator_rad();
    h->gust[k] = s.gust_now;
    h->theta[k] = theta;
    h->alpha[k] = plant_.alpha();
    h->q[k] = plant_.q();
    h->horizon_s[k] = link_ ? horizon_now() : shift_s_;
    h->data_age_s[k] = link_ ? age : d.downlink_s + additional_eff_s_;
    h->link_lost[k] = link_ && receiver_.lost() ? 1.0 : 0.0;
  }
  return i + 1 < n_samples_;
}

// Plant input (120 Hz): the elevator from the uplinked stick, the gust.
Simulation::PlantInput Simulation::plant_input_at(const RunState& s, double t) const {
  return {-config_.aircraft.stick_gain * uplink_.value_at(t - config_.delays.uplink_s),
          turbulence_.output() + gust_[s.plant_events]};
}

void Simulation::on_plant_input(RunState& s, double t) {
  const PlantInput in = plant_input_at(s, t);
  plant_.set_elevator_command(in.elevator_cmd_rad);
  s.gust_now = in.gust_m_s;
  ++s.plant_events;
  turbulence_.advance(s.turb);
  plant_.set_gust(s.gust_now);
}

RunResult Simulation::finish_run(RunState& s) {
  if (!link_) {
    // RMSTE's error against theta a fixed `lag` earlier, read from the run's
    // theta samples after the run (the same reads a theta delay line would
    // have given in the loop, without pushing and reading one per sample).
    const double lag = std::max(0.0, total_delay_s_ - shift_s_);
    const double dt = theta_hist_.dt_s();  // its grid t_k = k dt is the stick grid
    const long long cap = static_cast<long long>(theta_hist_.capacity());
    const double* th = th_.data();
    for (int k = 0; k < s.samples_done; ++k) {
      const auto K = static_cast<std::size_t>(k);
      // Sample k is the newest when it is read (count k + 1).
      const double theta_lag = value_on_grid(locate_on_grid((t_[K] - lag) / dt, k + 1, cap, false), 0.0,
                                             [th](long long j) { return th[j]; });
      eT_[K] = thT_[K] - theta_lag;
    }
  }
  RunResult r;
  r.metrics = compute_metrics(t_, thT_, eT_, eD_, th_, steps_, config_.metrics, s.samples_done);
  r.pilot_saturated = !config_.open_loop && pilot_.saturated();
  LinkRunStats& ls = r.link;
  if (link_) {
    ls.frames = static_cast<int>(receiver_.frames());
    ls.stale_frames = static_cast<int>(receiver_.stale_frames());
    ls.losses = receiver_.losses();
    ls.lost_s = s.lost_s;
  }
  if (s.base_n > 0) ls.rms_baseline_error_rad = std::sqrt(s.base_err2 / s.base_n);
  if (link_ && s.horizon_frames > 0) {
    ls.horizon_mean_s = s.horizon_sum / s.horizon_frames;
    ls.horizon_rms_error_s = compensator_ ? std::sqrt(s.horizon_err2 / s.horizon_frames) : 0.0;
  }
  return r;
}

}  // namespace reckon::sim
