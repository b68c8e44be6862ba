#include "identify/model_response.h"

#include "airframe/short_period.h"
#include "lti/discretise.h"

namespace reckon::identify {

ModelResponse model_response(const airframe::DimensionalDerivatives& d, const std::vector<double>& elevator_rad,
                             double dt_s, const OutputBiases& biases) {
  const lti::DiscreteStateSpace z = lti::c2d_zoh(airframe::pitch_attitude_model(d), dt_s);
  // States alpha, q, theta (short_period.h): the outputs are the states.
  const Eigen::Matrix3d Ad = z.Ad;
  const Eigen::Vector3d Bd = z.Bd.col(0);
  const std::size_t n = elevator_rad.size();
  ModelResponse r;
  r.alpha_rad.resize(n);
  r.q_rad_s.resize(n);
  r.theta_rad.resize(n);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  const double u0 = n ? elevator_rad.front() : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    r.alpha_rad[k] = x(0) + biases.alpha_rad;
    r.q_rad_s[k] = x(1) + biases.q_rad_s;
    r.theta_rad[k] = x(2) + biases.theta_rad;
    x = Ad * x + Bd * (elevator_rad[k] - u0);
  }
  return r;
}

}  // namespace reckon::identify
