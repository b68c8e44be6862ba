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
}

void TimeHistory::resize(std::size_t n) {
  for (auto* v : {&t, &theta_T, &theta_D, &theta_shown, &stick, &elevator, &gust, &theta}) v->assign(n, 0.0);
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
  const Rates& r = config_.rates;
  const double dt_stick = 1.0 / r.stick_hz, dt_tel = 1.0 / r.telemetry_hz, frame = 1.0 / r.display_hz;
  if (!config_.open_loop) pilot_ = Pilot(config_.pilot, dt_stick);
  turbulence_ = DiscreteTurbulence(config_.turbulence, config_.aircraft.flight_condition.airspeed_m_s, 1.0 / r.plant_hz);
  forcing_ = DiscreteForcing(config_.task.forcing_bandwidth_rad_s, config_.task.forcing_sigma_rad, dt_stick);
  const Delays& d = config_.delays;
  additional_eff_s_ = d.additional_effective_s(r.display_hz);
  total_delay_s_ = d.uplink_s + d.downlink_s + additional_eff_s_;
  frames_ = d.mode == AdditionalDelayMode::frames ? frames_for_delay(d.additional_s, frame) : 0;
  if (config_.compensator.active()) {
    stage_ = config_.compensator.make(frame, additional_eff_s_);
    shift_s_ = config_.compensator.compensated_delay_s ? config_.compensator.compensated_delay_s(additional_eff_s_) : 0.0;
  }
  const double down_cont = d.downlink_s + (d.mode == AdditionalDelayMode::interpolated ? d.additional_s : 0.0);
  uplink_ = DelayLine(dt_stick, d.uplink_s + 2 * dt_stick, 0.0, 0.0, d.interpolation);
  down_alpha_ = DelayLine(dt_tel, down_cont + 2 * dt_tel, 0.0, 0.0, d.interpolation);
  down_q_ = down_alpha_;
  down_theta_ = down_alpha_;
  theta_hist_ = DelayLine(dt_stick, total_delay_s_ + 2 * dt_stick, 0.0, 0.0, DelayInterpolation::linear);
  frame_alpha_ = FrameDelay(frames_);
  frame_q_ = FrameDelay(frames_);
  frame_theta_ = FrameDelay(frames_);
  const double duration = config_.duration_s > 0 ? config_.duration_s : config_.task.duration_s();
  if (!(duration > 0)) throw InputError("duration_s", format_number(duration), "must be > 0 (task is empty)");
  n_samples_ = static_cast<int>(std::floor(duration * r.stick_hz + 1e-9)) + 1;
  for (const Task::StepEvent& s : config_.task.steps()) steps_.push_back({s.t_s, s.from_rad, s.to_rad});
  for (auto* v : {&t_, &thT_, &eT_, &eD_, &th_}) v->assign(static_cast<std::size_t>(n_samples_), 0.0);
}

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
  theta_hist_.reset(0.0);
  frame_alpha_.reset(0.0);
  frame_q_.reset(0.0);
  frame_theta_.reset(0.0);

  const Delays& d = config_.delays;
  const double down_read = d.downlink_s + (d.mode == AdditionalDelayMode::interpolated ? d.additional_s : 0.0);
  const double lag = std::max(0.0, total_delay_s_ - shift_s_);
  const double K_G = config_.aircraft.stick_gain;
  const double inv_tick = 1.0 / tick_hz_;
  const std::size_t n_events = event_ticks_.size();

  double stick_hold = 0, shown_hold = 0, thD_hold = 0, gust_now = 0;
  long long second = 0;
  std::size_t ei = 0;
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
    }
    if (flags & 2u) {
      const double td = t - down_read;
      double a = down_alpha_.value_at(td), q = down_q_.value_at(td), th = down_theta_.value_at(td);
      if (frames_ > 0) {
        a = frame_alpha_.step(a);
        q = frame_q_.step(q);
        th = frame_theta_.step(th);
      }
      thD_hold = th;
      shown_hold = stage_ ? stage_->step({stick_hold, a, q, th}) : th;
    }
    if (flags & 4u) {
      const double thT = config_.task.command_at(t) + forcing_.next(task_rng);
      const double stick = config_.open_loop ? config_.pilot.gain * thT : pilot_.step(thT - shown_hold);
      stick_hold = stick;
      uplink_.push(stick);
      const double theta = plant_.theta();
      theta_hist_.push(theta);
      const auto k = static_cast<std::size_t>(i);
      t_[k] = t;
      thT_[k] = thT;
      eT_[k] = thT - theta_hist_.value_at(t - lag);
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
      }
      if (++i == n_samples_) break;
    }
    if (flags & 8u) {
      plant_.set_elevator_command(-K_G * uplink_.value_at(t - d.uplink_s));
      gust_now = turbulence_.output() + config_.gust.value(t);
      turbulence_.advance(turb_rng);
      plant_.set_gust(gust_now);
    }
    plant_.advance(gaps_[ei]);
    if (++ei == n_events) {
      ei = 0;
      ++second;
    }
  }
  RunResult r;
  r.metrics = compute_metrics(t_, thT_, eT_, eD_, th_, steps_, config_.metrics, n_samples_);
  r.pilot_saturated = !config_.open_loop && pilot_.saturated();
  return r;
}

}  // namespace reckon::sim
