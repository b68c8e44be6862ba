#pragma once
// A small, consistent OCM pilot model for sim's own tests (sim does not
// include hq; the real solution is tested in tests/sim_pilots). Internal
// model: e-like state, its rate, the stick (lag 10 rad/s).
#include <memory>

#include "sim/ocm_pilot.h"

namespace reckon::sim::testing {

inline std::shared_ptr<lti::KalmanPredictorRegulator> small_ocm_model() {
  auto m = std::make_shared<lti::KalmanPredictorRegulator>();
  m->A = lti::Matrix::Zero(3, 3);
  m->A << -0.5, 1.0, 0.0, -1.0, -1.4, 2.0, 0.0, 0.0, -10.0;
  m->B = lti::Matrix::Zero(3, 1);
  m->B(2, 0) = 1.0;
  m->C_y = lti::Matrix::Zero(2, 3);
  m->C_y << 1.0, 0.0, 0.0, 0.0, 1.0, 0.0;
  m->L = lti::Matrix::Zero(3, 2);
  m->L << 2.0, 0.1, 0.5, 1.5, 0.0, 0.0;
  m->K = lti::Matrix::Zero(1, 3);
  m->K << 3.0, 0.8, 0.0;
  m->neuromuscular_rate_rad_s = 10.0;
  m->delay_s = 0.2;
  m->observation_noise[0] = 0.03;
  m->observation_noise[1] = 0.2;
  m->motor_noise = 0.002;
  return m;
}

}  // namespace reckon::sim::testing
