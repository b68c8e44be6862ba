#include "compensate/washout.h"

#include <cmath>

#include "common/error.h"

namespace reckon::compensate {

double thesis_frame_s(double rate_hz) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0 || rate_hz > 1000)
    throw InputError("rate_hz", format_number(rate_hz), "must be finite, > 0 and <= 1000");
  return std::floor(1000.0 / rate_hz + 1e-9) / 1000.0;
}

Washout::Washout(double tau_s, double K_B) : tau_s_(tau_s), K_B_(K_B) {
  if (!std::isfinite(tau_s) || tau_s <= 0) throw InputError("washout tau", format_number(tau_s), "must be finite and > 0 (seconds)");
  if (!std::isfinite(K_B) || K_B == 0) throw InputError("washout K_B", format_number(K_B), "must be finite and non-zero");
}

lti::StateSpace Washout::state_space() const {
  // K s/(s+a) = K - K a/(s+a)
  const double a = a_rad_s();
  lti::StateSpace s(lti::Matrix::Constant(1, 1, -a), lti::Matrix::Constant(1, 1, a), lti::Matrix::Constant(1, 1, -K_B_),
                    lti::Matrix::Constant(1, 1, K_B_));
  s.name = "washout";
  return s;
}

lti::StateSpace Washout::complement_state_space() const {
  const double a = a_rad_s();
  // 1 - K s/(s+a) = (1 - K) + K a/(s+a)
  lti::StateSpace s(lti::Matrix::Constant(1, 1, -a), lti::Matrix::Constant(1, 1, a), lti::Matrix::Constant(1, 1, K_B_),
                    lti::Matrix::Constant(1, 1, 1.0 - K_B_));
  s.name = "washout-complement";
  return s;
}

double Washout::discrete_pole(double dt_s) const {
  if (!std::isfinite(dt_s) || dt_s <= 0) throw InputError("dt_s", format_number(dt_s), "must be finite and > 0");
  return std::exp(-dt_s / tau_s_);
}

DiscreteWashout::DiscreteWashout(const Washout& w, double dt_s) : A_(w.discrete_pole(dt_s)), K_B_(w.K_B()) {}

double DiscreteWashout::step(double in) {
  // theta_out[k] = K_B (theta_in[k] - theta_in[k-1]) + A theta_out[k-1]
  const double out = K_B_ * (in - in_prev_) + A_ * out_prev_;
  in_prev_ = in;
  out_prev_ = out;
  return out;
}

void DiscreteWashout::reset(double in) {
  in_prev_ = in;
  out_prev_ = 0.0;
}

}  // namespace reckon::compensate
