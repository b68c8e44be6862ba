#include "airframe/turbulence.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "common/limits.h"
#include "lti/lyapunov.h"
#include "lti/transfer_function.h"

namespace reckon::airframe {

std::string to_string(TurbulenceKind k) {
  switch (k) {
    case TurbulenceKind::none: return "none";
    case TurbulenceKind::von_karman_5_1: return "von_karman_5_1";
    case TurbulenceKind::von_karman_5_1_factored: return "von_karman_5_1_factored";
    case TurbulenceKind::dryden: return "dryden";
    case TurbulenceKind::thesis_monic_5_1: return "thesis_monic_5_1";
  }
  return "none";
}

TurbulenceKind turbulence_kind_from_string(const std::string& field, const std::string& s) {
  if (s == "none") return TurbulenceKind::none;
  if (s == "von_karman_5_1") return TurbulenceKind::von_karman_5_1;
  if (s == "dryden") return TurbulenceKind::dryden;
  if (s == "thesis_monic_5_1") return TurbulenceKind::thesis_monic_5_1;
  throw InputError(field, s, "must be none, von_karman_5_1, dryden or thesis_monic_5_1");
}

void TurbulenceSpec::validate() const {
  if (kind == TurbulenceKind::none) return;
  if (!(scale_length_m > 0) || !std::isfinite(scale_length_m))
    throw InputError("turbulence.scale_length", format_number(scale_length_m), "must be > 0");
  if (kind == TurbulenceKind::thesis_monic_5_1) {
    if (!(intensity >= 0) || !std::isfinite(intensity))
      throw InputError("turbulence.intensity", format_number(intensity), "must be finite and >= 0");
  } else {
    check_range("turbulence.sigma_w", sigma_w_m_s, limits::gust_m_s);
  }
  check_range("turbulence.scale_length", scale_length_m, {0, 1e5, true, "m", "a turbulence scale length"});
}

namespace {
// (s + .38 a)(s + 7.7 a)/((s + .48 a)(s + 1.22 a)(s + 11.1 a)), eq. 5.1.
lti::TransferFunction eq51_factored_monic(double a) {
  Eigen::VectorXcd z(2), p(3);
  z << -0.38 * a, -7.7 * a;
  p << -0.48 * a, -1.22 * a, -11.1 * a;
  lti::TransferFunction tf;
  tf.num = lti::poly_from_roots(z);
  tf.den = lti::poly_from_roots(p);
  return tf;
}
}  // namespace

lti::StateSpace turbulence_filter(const TurbulenceSpec& spec, double V) {
  spec.validate();
  if (!(V > 0) || !std::isfinite(V)) throw InputError("airspeed_m_s", format_number(V), "must be > 0");
  const double L = spec.scale_length_m;
  const double T = L / V;
  lti::TransferFunction tf;
  switch (spec.kind) {
    case TurbulenceKind::none:
      throw InputError("turbulence.model", "none", "has no forming filter");
    case TurbulenceKind::von_karman_5_1: {
      const double k = spec.sigma_w_m_s * std::sqrt(L / (std::numbers::pi * V));
      tf.num = lti::Vector(3);
      tf.num << k * 0.3398 * T * T, k * 2.7478 * T, k;
      tf.den = lti::Vector(4);
      tf.den << 0.1539 * T * T * T, 1.9754 * T * T, 2.9958 * T, 1.0;
      break;
    }
    case TurbulenceKind::von_karman_5_1_factored: {
      const double a = V / L;
      const double k = 2.2079 * a * spec.sigma_w_m_s * std::sqrt(L / (std::numbers::pi * V));
      tf = eq51_factored_monic(a);
      tf.num = k * tf.num;
      break;
    }
    case TurbulenceKind::dryden: {
      const double k = spec.sigma_w_m_s * std::sqrt(L / (std::numbers::pi * V));
      tf.num = lti::Vector(2);
      tf.num << k * std::sqrt(3.0) * T, k;
      tf.den = lti::Vector(3);
      tf.den << T * T, 2 * T, 1.0;
      break;
    }
    case TurbulenceKind::thesis_monic_5_1:
      tf = eq51_factored_monic(V / L);
      break;
  }
  lti::StateSpace ss = lti::to_state_space(tf);
  ss.states.clear();
  for (int i = 0; i < ss.n_states(); ++i) ss.states.push_back({"z" + std::to_string(i + 1), ""});
  ss.inputs = {{"w", "1"}};
  ss.outputs = {{"w_g", "m/s"}};
  ss.name = "turbulence_" + to_string(spec.kind);
  return ss;
}

double noise_intensity(const TurbulenceSpec& spec) {
  return spec.kind == TurbulenceKind::thesis_monic_5_1 ? spec.intensity : std::numbers::pi;
}

double turbulence_variance(const TurbulenceSpec& spec, double V) {
  if (spec.kind == TurbulenceKind::none) return 0.0;
  const lti::StateSpace f = turbulence_filter(spec, V);
  const lti::Matrix P = lti::lyapunov_continuous(f.A(), noise_intensity(spec) * f.B() * f.B().transpose());
  return (f.C() * P * f.C().transpose())(0, 0);
}

}  // namespace reckon::airframe
