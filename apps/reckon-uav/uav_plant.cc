#include "uav_plant.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::uav {

Turbulence turbulence_level(const std::string& field, const std::string& name) {
  constexpr double kt = 0.514444;  // m/s per knot
  Turbulence t;
  if (name == "none") t.sigma_w_m_s = 0.0;
  else if (name == "light") t.sigma_w_m_s = 0.1 * 15 * kt;
  else if (name == "moderate") t.sigma_w_m_s = 0.1 * 30 * kt;
  else if (name == "severe") t.sigma_w_m_s = 0.1 * 45 * kt;
  else throw InputError(field, name, "must be none, light, moderate or severe");
  return t;
}

UavPlant::UavPlant(const airframe::Aircraft& aircraft, double rate_hz, Turbulence turbulence, SensorNoise noise,
                   std::uint64_t seed)
    : aircraft_(aircraft), noise_(noise), rng_(seed) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz) || rate_hz > 10000)
    throw InputError("--rate", format_number(rate_hz), "must be in (0, 10000] Hz");
  const lti::StateSpace pm = aircraft.pitch_model();
  if (pm.n_states() < 3 || pm.states[0].name != "alpha" || pm.states[1].name != "q" || pm.states[2].name != "theta")
    throw InputError("aircraft", aircraft.name, "pitch model does not start with states alpha, q, theta");
  // A vertical gust w_g changes the aerodynamic angle of attack by w_g/V:
  // it acts through the same column of A as alpha itself.
  lti::Matrix B(pm.n_states(), 2);
  B.col(0) = pm.B().col(0);
  B.col(1) = pm.A().col(0);
  const lti::StateSpace with_gust(pm.A(), B, pm.C(), lti::Matrix::Zero(pm.n_outputs(), 2));
  plant_ = lti::c2d_zoh(with_gust, 1.0 / rate_hz);
  x_ = Eigen::VectorXd::Zero(pm.n_states());
  x_next_ = x_;
  const double V = aircraft.flight_condition.airspeed_m_s;
  if (turbulence.sigma_w_m_s > 0) {
    if (!(turbulence.scale_length_m > 0))
      throw InputError("turbulence scale_length_m", format_number(turbulence.scale_length_m), "must be positive");
    // First-order Markov gust, exactly discretised: correlation time L/V.
    gust_pole_ = std::exp(-V * plant_.dt_s / turbulence.scale_length_m);
    gust_sigma_alpha_ = turbulence.sigma_w_m_s / V;
    gust_alpha_ = gust_sigma_alpha_ * normal_(rng_);
  }
}

void UavPlant::set_stick(double stick_aft) {
  if (!std::isfinite(stick_aft)) throw InputError("stick", format_number(stick_aft), "must be finite");
  stick_ = stick_aft;
}

double UavPlant::elevator_command_rad() const {
  // Aft stick commands trailing-edge-up elevator: delta_e = -K_G x_s.
  return -aircraft_.stick_gain * stick_;
}

double UavPlant::elevator_rad() const {
  double d = elevator_command_rad();
  if (aircraft_.elevator_limit_rad > 0) d = std::clamp(d, -aircraft_.elevator_limit_rad, aircraft_.elevator_limit_rad);
  const double db = aircraft_.elevator_deadband_rad;  // dead zone from -db to +db
  if (std::abs(d) <= db) return 0.0;
  return d > 0 ? d - db : d + db;
}

void UavPlant::step() {
  const double u = elevator_rad();
  x_next_.noalias() = plant_.Ad * x_;
  x_next_ += plant_.Bd.col(0) * u + plant_.Bd.col(1) * gust_alpha_;
  x_.swap(x_next_);
  if (gust_sigma_alpha_ > 0)
    gust_alpha_ = gust_pole_ * gust_alpha_ + gust_sigma_alpha_ * std::sqrt(1 - gust_pole_ * gust_pole_) * normal_(rng_);
}

Telemetry UavPlant::telemetry() {
  Telemetry t{};
  t.true_alpha_rad = x_(0);
  t.true_q_rad_s = x_(1);
  t.true_theta_rad = x_(2);
  t.alpha_rad = t.true_alpha_rad + noise_.alpha_rad * normal_(rng_);
  t.q_rad_s = t.true_q_rad_s + noise_.pitch_rate_rad_s * normal_(rng_);
  t.theta_rad = t.true_theta_rad + noise_.pitch_rad * normal_(rng_);
  t.elevator_rad = elevator_rad();
  return t;
}

}  // namespace reckon::uav
