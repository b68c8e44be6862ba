#pragma once
// The model output of output-error estimation: the short-period airframe
// with pitch attitude (airframe::pitch_attitude_model, eq. 4.4-4.9 with
// theta' = q) discretised exactly for an elevator held over each sample
// (lti::c2d_zoh), started in trim (zero perturbation) at the first sample;
// the elevator enters as its perturbation from the first sample, and each
// measured output carries a constant bias (its trim value plus any sensor
// offset).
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
                             double dt_s, const OutputBiases& biases = {});

}  // namespace reckon::identify
