#include "sim/engine.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "common/error.h"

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
    if (!(v >= 0) || !std::isfinite(v) || v > 10.0) throw InputError(f, format_number(v), "must be in [0, 10] s");
  };
  check(uplink_s, "delays.uplink_s");
  check(downlink_s, "delays.downlink_s");
  check(additional_s, "delays.additional_s");
}

void DisplayStage::allow_horizon_changes(double max_horizon_s) {
  throw InputError("horizon", format_number(max_horizon_s), "this display stage cannot change its prediction horizon");
}
void DisplayStage::set_horizon_s(double tau_s) {
  throw InputError("horizon", format_number(tau_s), "this display stage cannot change its prediction horizon");
}

void LoopConfig::validate() const {
  aircraft.validate();
  plant.validate();
  rates.validate();
  delays.validate();
  if (!open_loop) pilot.validate();
  task.validate();
  turbulence.validate();
  gust.validate();
  metrics.validate();
  if (!(duration_s >= 0) || !std::isfinite(duration_s))
    throw InputError("duration_s", format_number(duration_s), "must be finite and >= 0");
  link.validate();
  if (link.active() && delays.mode == AdditionalDelayMode::frames)
    throw InputError("delays.mode", "frames", "a time-varying link (delay schedule or dropouts) needs mode = interpolated");
}

void TimeHistory::resize(std::size_t n) {
  for (auto* v : {&t, &theta_T, &theta_D, &theta_shown, &stick, &elevator, &gust, &theta, &horizon_s, &data_age_s, &link_lost})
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
        const Rates& r = config.rates;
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
        std::vector<int> distinct(gaps_.begin(), gaps_.end());
        return Plant(config.aircraft, config.plant, 1.0 / tick_hz_, distinct);
      }()) {
  for (int g : gaps_) gap_steps_.push_back(plant_.prepared_index(g));
  const Rates& r = config_.rates;
  const double dt_stick = 1.0 / r.stick_hz, dt_tel = 1.0 / r.telemetry_hz, frame = 1.0 / r.display_hz;
  if (!config_.open_loop) pilot_ = Pilot(config_.pilot, dt_stick);
  turbulence_ = DiscreteTurbulence(config_.turbulence, config_.aircraft.flight_condition.airspeed_m_s, 1.0 / r.plant_hz);
  forcing_ = DiscreteForcing(config_.task.forcing_bandwidth_rad_s, config_.task.forcing_sigma_rad, dt_stick);
  const Delays& d = config_.delays;
  additional_eff_s_ = d.additional_effective_s(r.display_hz);
  total_delay_s_ = d.uplink_s + d.downlink_s + additional_eff_s_;
  frames_ = d.mode == AdditionalDelayMode::frames ? frames_for_delay(d.additional_s, frame) : 0;
  const double duration = config_.duration_s > 0 ? config_.duration_s : config_.task.duration_s();
  if (!(duration > 0)) throw InputError("duration_s", format_number(duration), "must be > 0 (task is empty)");
  const LinkConditions& L = config_.link;
  link_ = L.active();
  double down_cont = d.downlink_s + (d.mode == AdditionalDelayMode::interpolated ? d.additional_s : 0.0);
  double hist_s = total_delay_s_;
  if (link_) {
    const double peak = L.added_delay.empty() ? d.additional_s : L.added_delay.max_s();
    fixed_horizon_s_ = !std::isnan(L.fixed_horizon_s) ? L.fixed_horizon_s
                       : L.added_delay.empty()       ? d.additional_s
                                                     : L.added_delay.mean_s(0.0, duration);
    if (std::isnan(L.fixed_horizon_s)) fixed_horizon_s_ += L.horizon_offset_s;
    if (fixed_horizon_s_ < 0 || fixed_horizon_s_ > L.max_horizon_s)
      throw InputError("link.horizon_offset_s", format_number(L.horizon_offset_s),
                       "puts the fixed horizon at " + format_number(fixed_horizon_s_) + " s, outside [0, max_horizon_s]");
    // The newest arrived sample is at most the peak delay plus a frame old
    // when it is read; the RMSTE history must reach back over the longest
    // silence as well.
    down_cont = d.downlink_s + peak + frame;
    double longest = 0;
    for (const Interval& g : L.dropouts) longest = std::max(longest, g.end_s - g.start_s);
    hist_s = d.uplink_s + down_cont + longest + L.link_timeout_s + 1.0;
    std::size_t cap = 4;
    while (static_cast<double>(cap) < (down_cont + frame) / dt_tel + 8) cap *= 2;
    in_flight_.assign(cap, InFlight{0, 0});
    flight_mask_ = cap - 1;
  }
  hist_max_s_ = hist_s;
  if (config_.compensator.active()) {
    const double built_for = link_ ? fixed_horizon_s_ : additional_eff_s_;
    stage_ = config_.compensator.make(frame, built_for);
    shift_s_ = config_.compensator.compensated_delay_s ? config_.compensator.compensated_delay_s(built_for) : 0.0;
    if (link_ && L.horizon != HorizonPolicy::fixed) stage_->allow_horizon_changes(L.max_horizon_s);
  }
  uplink_ = DelayLine(dt_stick, d.uplink_s + 2 * dt_stick, 0.0, 0.0, d.interpolation);
  down_alpha_ = DelayLine(dt_tel, down_cont + 2 * dt_tel, 0.0, 0.0, d.interpolation);
  down_q_ = down_alpha_;
  down_theta_ = down_alpha_;
  theta_hist_ = DelayLine(dt_stick, hist_s + 2 * dt_stick, 0.0, 0.0, DelayInterpolation::linear);
  frame_alpha_ = FrameDelay(frames_);
  frame_q_ = FrameDelay(frames_);
  frame_theta_ = FrameDelay(frames_);
  n_samples_ = static_cast<int>(std::floor(duration * r.stick_hz + 1e-9)) + 1;
  for (const Task::StepEvent& s : config_.task.steps()) steps_.push_back({s.t_s, s.from_rad, s.to_rad});
  for (auto* v : {&t_, &thT_, &eT_, &eD_, &th_}) v->assign(static_cast<std::size_t>(n_samples_), 0.0);
  // The task's command is deterministic: looked up once here, not per run
  // (the stick sample k falls on tick k * div_stick_, the same time run() computes).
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

RunResult Simulation::run(std::uint64_t seed, TimeHistory* h) {
  Rng turb_rng(derive_seed(seed, static_cast<std::uint64_t>(Stream::turbulence)));
  Rng sensor_rng(derive_seed(seed, static_cast<std::uint64_t>(Stream::sensor)));
  if (h) h->resize(static_cast<std::size_t>(n_samples_));
  plant_.reset();
  Rng task_rng(derive_seed(seed, static_cast<std::uint64_t>(Stream::task)));
  forcing_.reset(task_rng);
  if (!config_.open_loop) pilot_.reset(derive_seed(seed, static_cast<std::uint64_t>(Stream::pilot_remnant)));
  turbulence_.reset(turb_rng);
  if (stage_) stage_->reset();
  uplink_.reset(0.0);
  down_alpha_.reset(0.0);
  down_q_.reset(0.0);
  down_theta_.reset(0.0);
  if (link_) theta_hist_.reset(0.0);  // without a link RMSTE reads th_ after the run
  frame_alpha_.reset(0.0);
  frame_q_.reset(0.0);
  frame_theta_.reset(0.0);

  const Delays& d = config_.delays;
  const double down_read = d.downlink_s + (d.mode == AdditionalDelayMode::interpolated ? d.additional_s : 0.0);
  const double lag = std::max(0.0, total_delay_s_ - shift_s_);
  const double K_G = config_.aircraft.stick_gain;
  const double inv_tick = 1.0 / tick_hz_;
  const std::size_t n_events = event_ticks_.size();

  // Active link state (link_conditions.h).
  const LinkConditions& L = config_.link;
  Rng latency_rng(derive_seed(seed, kLatencyStream));
  added_ = DelaySchedule::Cursor(&L.added_delay);
  const bool scheduled = !L.added_delay.empty();
  const double frame_s = 1.0 / config_.rates.display_hz;
  std::size_t flight_head = 0, flight_n = 0;
  double newest_s = -1e300, newest_rx_s = 0, held_a = 0, held_q = 0, held_th = 0;
  double horizon = stage_ ? fixed_horizon_s_ : 0.0, estimate = 0;
  bool got_sample = false, estimated = false, lost = false;
  double horizon_sum = 0, horizon_err2 = 0;
  int horizon_frames = 0;  // frames after the first sample arrived
  double base_err2 = 0;
  int base_n = 0;
  const double base_lag = d.uplink_s + d.downlink_s;
  RunResult r;
  LinkRunStats& ls = r.link;
  const double first_age = d.downlink_s + (scheduled ? L.added_delay.at(0.0) : d.additional_s);

  double stick_hold = 0, shown_hold = 0, thD_hold = 0, gust_now = 0;
  long long second = 0;
  std::size_t ei = 0, plant_events = 0;
  int i = 0;
  double m[3];
  for (;;) {
    const int p = event_ticks_[ei];
    const unsigned flags = event_flags_[ei];
    const long long tick = second * tick_hz_ + p;
    const double t = static_cast<double>(tick) * inv_tick;
    if (flags & 1u) {
      plant_.measure(sensor_rng, m);
      down_alpha_.push(m[0]);
      down_q_.push(m[1]);
      down_theta_.push(m[2]);
      if (link_) {
        // Sent now, arrives after the downlink delay of this moment; lost
        // if it arrives inside a dropout.
        const double arrives = t + d.downlink_s + (scheduled ? added_.at(t) : d.additional_s);
        if (!in_dropout(L.dropouts, arrives) && flight_n <= flight_mask_) {
          in_flight_[(flight_head + flight_n) & flight_mask_] = {t, arrives};
          ++flight_n;
        }
      }
    }
    if (flags & 2u) {
      if (!link_) {
        const double td = t - down_read;
        const GridPoint at = down_alpha_.locate(td);  // the three lines share one grid
        double a = down_alpha_.value(at), q = down_q_.value(at), th = down_theta_.value(at);
        if (frames_ > 0) {
          a = frame_alpha_.step(a);
          q = frame_q_.step(q);
          th = frame_theta_.step(th);
        }
        thD_hold = th;
        shown_hold = stage_ ? stage_->step({stick_hold, a, q, th}) : th;
      } else {
        // Arrivals up to now; the newest time stamp wins (older, overtaken
        // samples are discarded). The rest stay in flight, in order.
        double best = newest_s, best_rx = newest_rx_s;
        std::size_t keep = 0;
        for (std::size_t k = 0; k < flight_n; ++k) {
          const InFlight f = in_flight_[(flight_head + k) & flight_mask_];
          if (f.arrives_s <= t) {
            if (f.sent_s > best) {
              best = f.sent_s;
              best_rx = f.arrives_s;
            }
          } else {
            in_flight_[(flight_head + keep++) & flight_mask_] = f;
          }
        }
        flight_n = keep;
        const bool fresh = best > newest_s;
        if (fresh) {
          newest_s = best;
          newest_rx_s = best_rx;
          got_sample = true;
          const GridPoint at = down_alpha_.locate(newest_s);
          held_a = down_alpha_.value(at);
          held_q = down_q_.value(at);
          held_th = down_theta_.value(at);
        }
        ++ls.frames;
        if (!fresh) ++ls.stale_frames;
        const bool now_lost = got_sample && t - newest_rx_s > L.link_timeout_s;
        if (now_lost && !lost) ++ls.losses;
        lost = now_lost;
        if (lost) ls.lost_s += frame_s;
        const double age = got_sample ? t - newest_s : first_age;
        if (stage_ && fresh && L.horizon != HorizonPolicy::fixed) {
          double tau;
          if (L.horizon == HorizonPolicy::tracking) {
            // Latency of the shown sample as the station measures it: display
            // time minus its time stamp (resolution-limited), plus noise;
            // the known fixed downlink part removed; smoothed (EWMA).
            const double res = L.stamp_resolution_s;
            const double stamp = res > 0 ? std::floor(newest_s / res + 1e-9) * res : newest_s;
            const double measured = t - stamp + L.latency_noise_s * latency_rng.normal() - d.downlink_s;
            estimate = estimated ? estimate + L.tracking_gain * (measured - estimate) : measured;
            estimated = true;
            tau = estimate;
          } else {
            tau = age - d.downlink_s;
          }
          // A horizon is a time ahead: below 0 or past the prepared range it
          // has no meaning, so the noisy estimate is kept inside.
          horizon = std::clamp(tau + L.horizon_offset_s, 0.0, L.max_horizon_s);
          stage_->set_horizon_s(horizon);
        }
        if (got_sample) {
          horizon_sum += horizon;
          const double miss = horizon - L.horizon_offset_s - (age - d.downlink_s);
          horizon_err2 += miss * miss;
          ++horizon_frames;
        }
        thD_hold = held_th;
        const double out = stage_ ? stage_->step({stick_hold, held_a, held_q, held_th, fresh}) : held_th;
        if (!lost) shown_hold = out;  // link lost: the display freezes on the last good picture
      }
    }
    if (flags & 4u) {
      const double thT = command_[static_cast<std::size_t>(i)] + forcing_.next(task_rng);
      const double stick = config_.open_loop ? config_.pilot.gain * thT : pilot_.step(thT - shown_hold);
      stick_hold = stick;
      uplink_.push(stick);
      const double theta = plant_.theta();
      const auto k = static_cast<std::size_t>(i);
      double age = 0;
      if (link_) {
        theta_hist_.push(theta);
        // The delay left between the aircraft and the display now.
        age = got_sample ? t - newest_s : first_age;
        const double lag_now = std::clamp(d.uplink_s + age - horizon, 0.0, hist_max_s_);
        eT_[k] = thT - theta_hist_.value_at(t - lag_now);
        if (t >= config_.metrics.start_s) {
          const double e = thT - theta_hist_.value_at(t - base_lag);
          base_err2 += e * e;
          ++base_n;
        }
      }
      t_[k] = t;
      thT_[k] = thT;
      eD_[k] = thT - shown_hold;
      th_[k] = theta;
      if (h) {
        h->t[k] = t;
        h->theta_T[k] = thT;
        h->theta_D[k] = thD_hold;
        h->theta_shown[k] = shown_hold;
        h->stick[k] = stick;
        h->elevator[k] = plant_.elevator_rad();
        h->gust[k] = gust_now;
        h->theta[k] = theta;
        h->horizon_s[k] = link_ ? horizon : shift_s_;
        h->data_age_s[k] = link_ ? age : d.downlink_s + additional_eff_s_;
        h->link_lost[k] = lost ? 1.0 : 0.0;
      }
      if (++i == n_samples_) break;
    }
    if (flags & 8u) {
      plant_.set_elevator_command(-K_G * uplink_.value_at(t - d.uplink_s));
      gust_now = turbulence_.output() + gust_[plant_events++];
      turbulence_.advance(turb_rng);
      plant_.set_gust(gust_now);
    }
    plant_.advance_prepared(gap_steps_[ei]);
    if (++ei == n_events) {
      ei = 0;
      ++second;
    }
  }
  if (!link_) {
    // RMSTE's error against theta a fixed `lag` earlier, read from the run's
    // theta samples after the run (the same reads a theta delay line would
    // have given in the loop, without pushing and reading one per sample).
    const double dt = theta_hist_.dt_s();  // its grid t_k = k dt is the stick grid
    const long long cap = static_cast<long long>(theta_hist_.capacity());
    const double* th = th_.data();
    for (int k = 0; k < n_samples_; ++k) {
      const auto K = static_cast<std::size_t>(k);
      // Sample k is the newest when it is read (count k + 1).
      const double theta_lag = value_on_grid(locate_on_grid((t_[K] - lag) / dt, k + 1, cap, false), 0.0,
                                             [th](long long j) { return th[j]; });
      eT_[K] = thT_[K] - theta_lag;
    }
  }
  r.metrics = compute_metrics(t_, thT_, eT_, eD_, th_, steps_, config_.metrics, n_samples_);
  r.pilot_saturated = !config_.open_loop && pilot_.saturated();
  if (base_n > 0) ls.rms_baseline_error_rad = std::sqrt(base_err2 / base_n);
  if (link_ && horizon_frames > 0) {
    ls.horizon_mean_s = horizon_sum / horizon_frames;
    ls.horizon_rms_error_s = stage_ ? std::sqrt(horizon_err2 / horizon_frames) : 0.0;
  }
  return r;
}

}  // namespace reckon::sim
