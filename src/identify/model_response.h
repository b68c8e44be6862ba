#pragma once
// The model output of output-error estimation: the short-period airframe
// with pitch attitude (airframe::pitch_attitude_model, eq. 4.4-4.9 with
// theta' = q) discretised exactly for an elevator held over each sample
// (lti::c2d_zoh), started in trim (zero perturbation) at the first sample;
// the elevator enters as its perturbation from the first sample, and each
// measured output carries a constant bias (its trim value plus any sensor
// offset). An input delay tau (either sign: a recorded elevator that lags or
// leads the one the airframe felt) shifts the held elevator by tau; with
// tau = m dt + f, 0 <= f < dt, the exact step is
//   x_{k+1} = Phi(dt) x_k + Gamma(dt - f) u_{k-m} + Phi(dt - f) Gamma(f) u_{k-m-1}
// (Phi, Gamma the ZOH pair of lti::c2d_zoh; samples before the first and
// after the last are held).
#include <vector>

#include "airframe/derivatives.h"

namespace reckon::identify {

struct OutputBiases {
  double alpha_rad = 0.0, q_rad_s = 0.0, theta_rad = 0.0;
};

struct ModelResponse {
  std::vector<double> alpha_rad, q_rad_s, theta_rad;
};

// elevator_rad in body axes, sampled every dt_s.
ModelResponse model_response(const airframe::DimensionalDerivatives& d, const std::vector<double>& elevator_rad,
                             double dt_s, const OutputBiases& biases = {},
                             double input_delay_s = 0.0);

}  // namespace reckon::identify
