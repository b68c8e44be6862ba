#include "identify/model_response.h"

#include <algorithm>
#include <cmath>

#include "airframe/short_period.h"
#include "lti/discretise.h"

namespace reckon::identify {

ModelResponse model_response(const airframe::DimensionalDerivatives& d, const std::vector<double>& elevator_rad,
                             double dt_s, const OutputBiases& biases,
                             double input_delay_s) {
  const lti::StateSpace airframe_model = airframe::pitch_attitude_model(d);
  const lti::DiscreteStateSpace z = lti::c2d_zoh(airframe_model, dt_s);
  // States alpha, q, theta (short_period.h): the outputs are the states.
  const Eigen::Matrix3d Ad = z.Ad;
  const long m = static_cast<long>(std::floor(input_delay_s / dt_s));
  const double f = input_delay_s - static_cast<double>(m) * dt_s;
  Eigen::Vector3d G0 = z.Bd.col(0), G1 = Eigen::Vector3d::Zero();
  if (f > 1e-12 * dt_s) {
    const lti::DiscreteStateSpace rest = lti::c2d_zoh(airframe_model, dt_s - f);
    G0 = rest.Bd.col(0);
    G1 = rest.Ad * lti::c2d_zoh(airframe_model, f).Bd.col(0);
  }
  const long n = static_cast<long>(elevator_rad.size());
  if (n == 0) return {};
  auto u = [&](long j) { return elevator_rad[static_cast<std::size_t>(std::clamp(j, 0L, n - 1))]; };
  ModelResponse r;
  r.alpha_rad.resize(elevator_rad.size());
  r.q_rad_s.resize(elevator_rad.size());
  r.theta_rad.resize(elevator_rad.size());
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  const double u0 = n ? elevator_rad.front() : 0.0;
  for (long k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    r.alpha_rad[i] = x(0) + biases.alpha_rad;
    r.q_rad_s[i] = x(1) + biases.q_rad_s;
    r.theta_rad[i] = x(2) + biases.theta_rad;
    x = Ad * x + G0 * (u(k - m) - u0) + G1 * (u(k - m - 1) - u0);
  }
  return r;
}

}  // namespace reckon::identify
