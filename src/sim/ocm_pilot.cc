#include "sim/ocm_pilot.h"

#include <cmath>

#include "common/error.h"
#include "lti/matrix_exponential.h"

namespace reckon::sim {

void validate_ocm_pilot(const lti::KalmanPredictorRegulator& m) {
  const lti::Matrix &A = m.A, &B = m.B, &C_y = m.C_y, &L = m.L, &K = m.K;
  const Eigen::Index n = A.rows();
  if (n < 1 || A.cols() != n || B.rows() != n || B.cols() != 1 || C_y.rows() != 2 || C_y.cols() != n ||
      L.rows() != n || L.cols() != 2 || K.rows() != 1 || K.cols() != n)
    throw InputError("pilot.ocm", std::to_string(n) + " states", "inconsistent OCM pilot matrices");
  if (n > kMaxStates) throw InputError("pilot.ocm", std::to_string(n) + " states", "more than the simulation's state capacity");
  if (!A.allFinite() || !B.allFinite() || !C_y.allFinite() || !L.allFinite() || !K.allFinite())
    throw InputError("pilot.ocm", "matrices", "must be finite");
  auto positive = [](double v, const char* f) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(f, format_number(v), "must be finite and > 0");
  };
  auto nonneg = [](double v, const char* f) {
    if (!(v >= 0) || !std::isfinite(v)) throw InputError(f, format_number(v), "must be finite and >= 0");
  };
  positive(m.neuromuscular_rate_rad_s, "pilot.ocm.neuromuscular_rate_rad_s");
  positive(m.delay_s, "pilot.observation_delay_s");
  nonneg(m.observation_noise[0], "pilot.ocm.observation_noise_e");
  nonneg(m.observation_noise[1], "pilot.ocm.observation_noise_e_dot");
  nonneg(m.motor_noise, "pilot.ocm.motor_noise");
}

OcmPilotDynamics::OcmPilotDynamics(std::shared_ptr<const lti::KalmanPredictorRegulator> model, double dt_s, double rate_window_s,
                                   double command_rms_rad, bool remnant)
    : model_(std::move(model)), dt_(dt_s), window_(rate_window_s) {
  if (!model_) throw InputError("pilot.model", "ocm", "no OCM solution was provided");
  const lti::KalmanPredictorRegulator& m = *model_;
  validate_ocm_pilot(m);
  if (!(rate_window_s >= dt_s) || !std::isfinite(rate_window_s))
    throw InputError("pilot.rate_window_s", format_number(rate_window_s), "must be >= the stick period");
  if (!(command_rms_rad > 0) || !std::isfinite(command_rms_rad))
    throw InputError("pilot.command_rms_deg", format_number(command_rms_rad * 57.29577951308232), "must be finite and > 0");
  n_ = static_cast<int>(m.A.rows());
  tau_ = m.delay_s;
  // z' = A z + B nu over one held stick period.
  const lti::DelayIntegral dz = lti::van_loan(m.A, m.B, dt_s);
  Az_ = dz.phi;
  Bz_ = dz.gamma.col(0);
  // w' = (A - L C_y) w + L (y - C_y z(t - tau)).
  const lti::DelayIntegral dw = lti::van_loan(m.A - m.L * m.C_y, m.L, dt_s);
  Aw_ = dw.phi;
  Bw_ = dw.gamma;
  Phi_ = lti::expm(m.A * tau_);
  K_ = m.K.row(0).transpose();
  Cy0_ = m.C_y.row(0).transpose();
  Cy1_ = m.C_y.row(1).transpose();
  a_u_ = std::exp(-m.neuromuscular_rate_rad_s * dt_s);
  const double var = command_rms_rad * command_rms_rad;
  if (remnant) {
    // Intensity V -> variance V/dt per held sample (header).
    sig_[0] = std::sqrt(m.observation_noise[0] * var / dt_s);
    sig_[1] = std::sqrt(m.observation_noise[1] * var / dt_s);
    sig_[2] = std::sqrt(m.motor_noise * var / dt_s);
  }
  z_ = VecX::Zero(n_);
  w_ = VecX::Zero(n_);
  tmp_ = VecX::Zero(n_);
  chi_ = VecX::Zero(n_);
  e_line_ = DelayLine(dt_s, tau_ + window_ + 2 * dt_s, 0.0, 0.0, DelayInterpolation::linear);
  cz0_line_ = DelayLine(dt_s, tau_ + 2 * dt_s, 0.0, 0.0, DelayInterpolation::linear);
  cz1_line_ = cz0_line_;
}

void OcmPilotDynamics::reset(std::uint64_t seed) {
  z_.setZero();
  w_.setZero();
  u_ = 0;
  k_ = 0;
  e_line_.reset(0.0);
  cz0_line_.reset(0.0);
  cz1_line_.reset(0.0);
  rng_.reseed(seed);
  noise_[0] = noise_[1] = noise_[2] = 0;
}

double OcmPilotDynamics::step(double e) {
  const double t = static_cast<double>(k_) * dt_;
  ++k_;
  e_line_.push(e);
  double cz0 = 0, cz1 = 0;
  for (int i = 0; i < n_; ++i) {
    cz0 += Cy0_(i) * z_(i);
    cz1 += Cy1_(i) * z_(i);
  }
  cz0_line_.push(cz0);
  cz1_line_.push(cz1);
  // What he perceives now: the error tau ago and its rate, with remnant.
  const double ed = e_line_.value_at(t - tau_);
  const double ed_dot = (ed - e_line_.value_at(t - tau_ - window_)) / window_;
  noise_[0] = sig_[0] > 0 ? sig_[0] * rng_.normal() : 0.0;
  noise_[1] = sig_[1] > 0 ? sig_[1] * rng_.normal() : 0.0;
  noise_[2] = sig_[2] > 0 ? sig_[2] * rng_.normal() : 0.0;
  const double r0 = ed + noise_[0] - cz0_line_.value_at(t - tau_);
  const double r1 = ed_dot + noise_[1] - cz1_line_.value_at(t - tau_);
  // nu = -K (z + Phi w) from the states at t (no feedthrough from y).
  small_matvec(Phi_.data(), n_, w_.data(), chi_.data());
  double nu = 0;
  for (int i = 0; i < n_; ++i) nu -= K_(i) * (z_(i) + chi_(i));
  const double stick = u_;
  // Advance over the held period.
  small_matvec(Az_.data(), n_, z_.data(), tmp_.data());
  for (int i = 0; i < n_; ++i) z_(i) = tmp_(i) + Bz_(i) * nu;
  small_matvec(Aw_.data(), n_, w_.data(), tmp_.data());
  const double* b0 = Bw_.data();
  const double* b1 = b0 + n_;
  for (int i = 0; i < n_; ++i) w_(i) = tmp_(i) + b0[i] * r0 + b1[i] * r1;
  const double Lu = model_->neuromuscular_rate_rad_s;
  u_ = a_u_ * u_ + (1.0 - a_u_) * (nu / Lu + noise_[2]);
  return stick;
}

}  // namespace reckon::sim
