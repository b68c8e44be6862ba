#include "compensate/velocity_predictor.h"

#include <cmath>
#include <numbers>

#include "common/error.h"

namespace reckon::compensate {

VelocityPredictor::VelocityPredictor(const VelocityPredictorOptions& o) : options_(o) {
  if (!std::isfinite(o.delay_s) || o.delay_s < 0) throw InputError("delay", format_number(o.delay_s), "must be finite and >= 0");
  if (!std::isfinite(o.rate_hz) || o.rate_hz <= 0) throw InputError("rate", format_number(o.rate_hz), "must be finite and > 0 (Hz)");
  if (!std::isfinite(o.tuning_hz) || o.tuning_hz <= 0 || o.tuning_hz >= o.rate_hz / 2)
    throw InputError("tuning", format_number(o.tuning_hz), "must be > 0 and below the Nyquist frequency " + format_number(o.rate_hz / 2) + " Hz");
  const double w = 2 * std::numbers::pi * o.tuning_hz, T = 1.0 / o.rate_hz, tau = o.delay_s;
  Eigen::Matrix3d M;
  Eigen::Vector3d r;
  for (int k = 0; k < 3; ++k) {
    M(0, k) = w * std::sin(k * w * T);
    M(1, k) = w * std::cos(k * w * T);
    M(2, k) = 1.0;
  }
  r << std::cos(w * tau) - 1.0, std::sin(w * tau), tau;
  Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
  if (!lu.isInvertible()) throw InputError("tuning", format_number(o.tuning_hz), "gives a singular coefficient system at this rate");
  const Eigen::Vector3d b = lu.solve(r);
  b_ = {b(0), b(1), b(2)};
}

std::complex<double> VelocityPredictor::response(double w) const {
  const std::complex<double> j(0, 1);
  const double T = dt_s();
  return 1.0 + j * w * (b_[0] + b_[1] * std::exp(-j * w * T) + b_[2] * std::exp(-2.0 * j * w * T));
}

lti::DelayedSystem VelocityPredictor::pilot_view(const lti::StateSpace& plant, double additional_delay_s) const {
  const double D = plant.delay_s() + additional_delay_s, T = dt_s();
  lti::StateSpace pos(plant.A(), plant.B(), plant.C(), plant.D());
  std::vector<lti::DelayedTerm> terms{{pos, D}};
  const lti::Matrix Cr = plant.C() * plant.A(), Dr = plant.C() * plant.B();
  for (int k = 0; k < 3; ++k)
    terms.push_back({lti::StateSpace(plant.A(), plant.B(), b_[static_cast<std::size_t>(k)] * Cr, b_[static_cast<std::size_t>(k)] * Dr),
                     D + k * T});
  return lti::DelayedSystem(std::move(terms));
}

}  // namespace reckon::compensate
