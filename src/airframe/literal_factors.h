#pragma once
// Short-period literal factors of the pitch-attitude transfer function
//
//   theta/delta_e = -K_theta (s + 1/T_theta2) / (s (s^2 + 2 zeta_sp omega_sp s + omega_sp^2))
//
// from the dimensional derivatives (eq. A.2, A.3, A.13, A.14), and the way
// back: a derivative set that reproduces given literal factors exactly.
//
// K_theta is quoted in the pilot's sign, the way Tables A.1/A.2 print it: it
// is the gain of theta per trailing-edge-UP elevator, K_theta =
// -(M_delta_e + M_alpha_dot Z_delta_e / u0), positive for a conventional
// aircraft. The body-axis theta/delta_e gain is -K_theta.
#include "airframe/derivatives.h"

namespace reckon::airframe {

struct LiteralFactors {
  double omega_sp_rad_s = 0.0;  // short-period natural frequency (A.13)
  double zeta_sp = 0.0;         // short-period damping ratio (A.14)
  double T_theta2_s = 0.0;      // numerator time constant (A.3 ratio; A.12)
  double K_theta = 0.0;         // 1/s^2, theta per trailing-edge-up elevator (pilot's sign)
};

// Numerator and denominator coefficients of eq. A.2/A.3.
struct ShortPeriodPolynomials {
  double den_s1 = 0.0;  // Delta_sp = s^2 + den_s1 s + den_s0          (A.2)
  double den_s0 = 0.0;
  double num_s1 = 0.0;  // N_sp = num_s1 s + num_s0 (body axes, per rad)  (A.3)
  double num_s0 = 0.0;
};
ShortPeriodPolynomials short_period_polynomials(const DimensionalDerivatives& d);

// Throws NumericalError when the short period is not an oscillatory-or-real
// stable pair with omega_sp^2 > 0, or the numerator has no finite zero.
LiteralFactors literal_factors(const DimensionalDerivatives& d);

// Throws InputError for omega_sp <= 0, T_theta2 <= 0, K_theta == 0 or any
// non-finite value.
void validate(const LiteralFactors& lf, const std::string& prefix = "literal_factors");

// An equivalent derivative set that reproduces `lf` exactly, with the
// assumptions M_alpha_dot = 0 and Z_delta_e = 0 (elevator lift neglected):
//   Z_alpha/u0 = -1/T_theta2, M_delta_e = -K_theta,
//   M_q = -2 zeta omega + 1/T_theta2, M_alpha = -omega^2 + M_q Z_alpha/u0.
// Only Z_alpha/u0 enters the models, so u0 only scales Z_alpha.
DimensionalDerivatives equivalent_derivatives(const LiteralFactors& lf, double u0_m_s);

}  // namespace reckon::airframe
