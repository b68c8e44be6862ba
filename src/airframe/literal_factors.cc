#include "airframe/literal_factors.h"

#include <cmath>

#include "airframe/validate.h"
#include "common/error.h"

namespace reckon::airframe {

ShortPeriodPolynomials short_period_polynomials(const DimensionalDerivatives& d) {
  const double u0 = d.u0_m_s;
  ShortPeriodPolynomials p;
  // Eq. A.2: Delta_sp = s^2 - (M_q + M_alpha_dot + Z_alpha/u0) s + Z_alpha M_q/u0 - M_alpha.
  p.den_s1 = -(d.M_q_per_s + d.M_alpha_dot_per_s + d.Z_alpha_m_s2 / u0);
  p.den_s0 = d.Z_alpha_m_s2 * d.M_q_per_s / u0 - d.M_alpha_per_s2;
  // Eq. A.3: N_sp = (M_de + M_alpha_dot Z_de/u0) s + (M_alpha Z_de - M_de Z_alpha)/u0.
  p.num_s1 = d.M_delta_e_per_s2 + d.M_alpha_dot_per_s * d.Z_delta_e_m_s2 / u0;
  p.num_s0 = (d.M_alpha_per_s2 * d.Z_delta_e_m_s2 - d.M_delta_e_per_s2 * d.Z_alpha_m_s2) / u0;
  return p;
}

LiteralFactors literal_factors(const DimensionalDerivatives& d) {
  validate(d);
  const ShortPeriodPolynomials p = short_period_polynomials(d);
  if (!(p.den_s0 > 0.0))
    throw NumericalError("short period has omega_sp^2 = Z_alpha M_q/u0 - M_alpha = " + format_number(p.den_s0) +
                         " <= 0 (statically unstable or neutral): no literal factors");
  if (p.num_s0 == 0.0 || p.num_s1 == 0.0)
    throw NumericalError("theta/delta_e numerator has no finite zero (N_sp = " + format_number(p.num_s1) + " s + " +
                         format_number(p.num_s0) + "): T_theta2 undefined");
  LiteralFactors lf;
  lf.omega_sp_rad_s = std::sqrt(p.den_s0);              // A.13
  lf.zeta_sp = p.den_s1 / (2.0 * lf.omega_sp_rad_s);     // A.14
  lf.T_theta2_s = p.num_s1 / p.num_s0;                   // ratio of the A.3 factors
  lf.K_theta = -p.num_s1;                                // pilot's sign (see header)
  return lf;
}

void validate(const LiteralFactors& lf, const std::string& prefix) {
  require_positive(lf.omega_sp_rad_s, prefix + ".omega_sp_rad_s");
  require_finite(lf.zeta_sp, prefix + ".zeta_sp");
  require_positive(lf.T_theta2_s, prefix + ".T_theta2_s");
  require_finite(lf.K_theta, prefix + ".K_theta_per_s2");
  if (lf.K_theta == 0.0) throw InputError(prefix + ".K_theta_per_s2", "0", "must not be zero");
}

DimensionalDerivatives equivalent_derivatives(const LiteralFactors& lf, double u0_m_s) {
  validate(lf);
  require_positive(u0_m_s, "airspeed");
  DimensionalDerivatives d;
  d.u0_m_s = u0_m_s;
  const double Za_u0 = -1.0 / lf.T_theta2_s;
  d.Z_alpha_m_s2 = Za_u0 * u0_m_s;
  d.Z_delta_e_m_s2 = 0.0;
  d.M_alpha_dot_per_s = 0.0;
  d.M_delta_e_per_s2 = -lf.K_theta;
  d.M_q_per_s = -2.0 * lf.zeta_sp * lf.omega_sp_rad_s - Za_u0;
  d.M_alpha_per_s2 = d.M_q_per_s * Za_u0 - lf.omega_sp_rad_s * lf.omega_sp_rad_s;
  return d;
}

}  // namespace reckon::airframe
