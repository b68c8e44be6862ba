#pragma once
// The OCM's random tracking command (thesis 2.4.3; criteria.md 5): white
// noise through the second-order Butterworth colouring filter
//   c = omega_w^2 / (s^2 + sqrt(2) omega_w s + omega_w^2) n,
// scaled so that c has standard deviation sigma. Stepped exactly at a fixed
// period: the state (c, c_dot) moves by e^{A dt} and receives a draw of the
// exact one-step covariance Qd = P - e^{A dt} P e^{A' dt} (P: the stationary
// covariance), so every sample has variance sigma^2 whatever the rate. Each
// run starts from a draw of the stationary distribution.
#include "sim/random.h"
#include "sim/types.h"

namespace reckon::sim {

class DiscreteForcing {
 public:
  DiscreteForcing() = default;
  // bandwidth 0 or sigma 0: inactive (always 0).
  DiscreteForcing(double bandwidth_rad_s, double sigma, double dt_s);
  bool active() const { return active_; }
  void reset(Rng& rng);
  // The command now, then one step on.
  double next(Rng& rng);

 private:
  bool active_ = false;
  Eigen::Matrix2d Ad_ = Eigen::Matrix2d::Zero(), Lq_ = Eigen::Matrix2d::Zero(), Lp_ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
};

}  // namespace reckon::sim
