#include "identify/model_response.h"

namespace reckon::identify {

ModelResponse model_response(const airframe::DimensionalDerivatives& d, const std::vector<double>& elevator_rad,
                             double dt_s, const OutputBiases& biases, double input_delay_s) {
  airframe::validate(d);
  ShortPeriodCandidate<double> c;
  c.d = {d.M_q_per_s, d.M_alpha_dot_per_s, d.Z_alpha_m_s2, d.M_alpha_per_s2, d.M_delta_e_per_s2, d.Z_delta_e_m_s2};
  c.u0_m_s = d.u0_m_s;
  c.alpha_bias = biases.alpha_rad;
  c.q_bias = biases.q_rad_s;
  c.theta_bias = biases.theta_rad;
  c.nz_bias = biases.nz_g;
  c.input_delay_s = input_delay_s;
  ModelResponse r;
  for (auto* v : {&r.alpha_rad, &r.q_rad_s, &r.theta_rad, &r.nz_g}) v->resize(elevator_rad.size());
  simulate_candidate(c, elevator_rad, dt_s, true, [&](std::size_t k, double a, double q, double th, double nz) {
    r.alpha_rad[k] = a;
    r.q_rad_s[k] = q;
    r.theta_rad[k] = th;
    r.nz_g[k] = nz;
  });
  return r;
}

}  // namespace reckon::identify
