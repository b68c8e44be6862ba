#include "compensate/turbulence.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "compensate/state_predictor.h"
#include "lti/transfer_function.h"

namespace reckon::compensate {

lti::StateSpace turbulence_filter(const TurbulenceOptions& o) {
  auto positive = [](const char* f, double v) {
    if (!std::isfinite(v) || v <= 0) throw InputError(f, format_number(v), "must be finite and > 0");
  };
  positive("airspeed_ft_s", o.airspeed_ft_s);
  positive("scale_length_ft", o.scale_length_ft);
  positive("sigma_ft_s", o.sigma_ft_s);
  const double a = o.airspeed_ft_s / o.scale_length_ft;
  const double k = 2.2079 * a * o.sigma_ft_s * std::sqrt(o.scale_length_ft / (std::numbers::pi * o.airspeed_ft_s));
  Eigen::VectorXcd zeros(2), poles(3);
  zeros << -0.38 * a, -7.7 * a;
  poles << -0.48 * a, -1.22 * a, -11.1 * a;
  lti::TransferFunction tf;
  tf.num = k * lti::poly_from_roots(zeros);
  tf.den = lti::poly_from_roots(poles);
  lti::StateSpace s = lti::to_state_space(tf);
  s.states = {{"z1", ""}, {"z2", ""}, {"z3", ""}};
  s.inputs = {{"w", "1"}};
  s.outputs = {{"w_g", "ft/s"}};
  s.name = "turbulence (eq. 5.1)";
  return s;
}

lti::Matrix gust_input(const airframe::Aircraft& ac, const lti::StateSpace& model) {
  const auto& d = ac.derivatives;
  if (!(d.u0_m_s > 0)) throw InputError("u0_m_s", format_number(d.u0_m_s), "must be > 0 for the gust input");
  const double alpha_g = 0.3048 / d.u0_m_s;  // rad per ft/s of vertical gust
  const double za = d.Z_alpha_m_s2 / d.u0_m_s;
  lti::Matrix Bg = lti::Matrix::Zero(model.n_states(), 1);
  const lti::Matrix ra = state_row(model, "alpha", "gust input");
  const lti::Matrix rq = state_row(model, "q", "gust input");
  Bg += ra.transpose() * (za * alpha_g);
  Bg += rq.transpose() * ((d.M_alpha_per_s2 + d.M_alpha_dot_per_s * za) * alpha_g);
  return Bg;
}

AugmentedModel augment_with_turbulence(const lti::StateSpace& m, const lti::Matrix& Bg, const lti::StateSpace& f) {
  const auto n = m.n_states(), nz = f.n_states();
  lti::Matrix A = lti::Matrix::Zero(n + nz, n + nz);
  A.topLeftCorner(n, n) = m.A();
  A.topRightCorner(n, nz) = Bg * f.C();
  A.bottomRightCorner(nz, nz) = f.A();
  lti::Matrix B = lti::Matrix::Zero(n + nz, 1);
  B.topRows(n) = m.B();
  lti::Matrix C = lti::Matrix::Zero(m.n_outputs(), n + nz);
  C.leftCols(n) = m.C();
  AugmentedModel out{lti::StateSpace(A, B, C, m.D(), m.delay_s()), lti::Matrix::Zero(n + nz, 2)};
  out.G.block(n, 0, nz, 1) = f.B();
  out.G.block(0, 1, n, 1) = m.B();
  out.sys.states = m.states;
  for (const auto& s : f.states) out.sys.states.push_back(s);
  out.sys.inputs = m.inputs;
  out.sys.outputs = m.outputs;
  out.sys.name = m.name + " + turbulence";
  return out;
}

}  // namespace reckon::compensate
