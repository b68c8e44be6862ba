#include "sim/forcing.h"

#include <cmath>

#include "common/error.h"
#include "lti/matrix_exponential.h"

namespace reckon::sim {

DiscreteForcing::DiscreteForcing(double w, double sigma, double dt_s) {
  if (!(w >= 0) || !std::isfinite(w)) throw InputError("task.bandwidth_rad_s", format_number(w), "must be finite and >= 0");
  if (!(sigma >= 0) || !std::isfinite(sigma)) throw InputError("task.sigma_deg", format_number(sigma), "must be finite and >= 0");
  if (!(dt_s > 0)) throw InputError("stick rate", format_number(1.0 / dt_s), "must be > 0");
  active_ = w > 0 && sigma > 0;
  if (!active_) return;
  // Stationary covariance of (c, c_dot) in closed form: var c = sigma^2,
  // var c_dot = omega_w^2 sigma^2, uncorrelated (d/dt E[c^2] = 0).
  Eigen::Matrix2d P;
  P << sigma * sigma, 0.0, 0.0, w * w * sigma * sigma;
  lti::Matrix A(2, 2);
  A << 0.0, 1.0, -w * w, -std::sqrt(2.0) * w;
  Ad_ = lti::expm(A * dt_s);
  Eigen::Matrix2d Qd = P - Ad_ * P * Ad_.transpose();
  Qd = 0.5 * (Qd + Qd.transpose());
  Lq_ = Eigen::LLT<Eigen::Matrix2d>(Qd).matrixL();
  Lp_ = Eigen::LLT<Eigen::Matrix2d>(P).matrixL();
}

void DiscreteForcing::reset(Rng& rng) {
  if (!active_) return;
  const Eigen::Vector2d n(rng.normal(), rng.normal());
  x_ = Lp_ * n;
}

double DiscreteForcing::next(Rng& rng) {
  if (!active_) return 0.0;
  const double c = x_(0);
  const Eigen::Vector2d n(rng.normal(), rng.normal());
  x_ = Ad_ * x_ + Lq_ * n;
  return c;
}

}  // namespace reckon::sim
