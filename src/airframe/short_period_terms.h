#pragma once
// The short-period arithmetic on any scalar type T: double, or ceres::Jet
// for identify's automatic derivatives through the exact discretised model.
// derivatives.cc and short_period.cc compute with T = double through these,
// so the formulas exist once (thesis eq. A.4-A.9, 4.6-4.7).
#include "airframe/units.h"

namespace reckon::airframe {

// The nondimensional derivatives as T (CD0 included: it enters Z_alpha).
template <class T>
struct DerivativeTerms {
  T CL_alpha, CD0, CL_delta_e, Cm_alpha, Cm_alpha_dot, Cm_q, Cm_delta_e;
};

// The dimensional derivatives as T; u0 is the flight condition's.
template <class T>
struct DimensionalTerms {
  T M_q, M_alpha_dot, Z_alpha, M_alpha, M_delta_e, Z_delta_e;
};

// Eq. A.4-A.9 (Q dynamic pressure, S wing area, cbar chord, u0 airspeed,
// m mass, Iy pitch inertia; SI). Inputs are checked by the caller
// (dimensional_derivatives).
template <class T>
DimensionalTerms<T> dimensional_terms(const DerivativeTerms<T>& c, double Q, double S, double cbar, double u0, double m,
                                      double Iy) {
  DimensionalTerms<T> d;
  d.M_q = c.Cm_q * cbar / (2.0 * u0) * (Q * S * cbar) / Iy;              // A.4
  d.M_alpha_dot = c.Cm_alpha_dot * Q * S * cbar * cbar / (2.0 * u0 * Iy);  // A.5
  d.Z_alpha = -(c.CL_alpha + c.CD0) * Q * S / m;                           // A.6
  d.M_alpha = c.Cm_alpha * (Q * S * cbar) / Iy;                            // A.7
  d.M_delta_e = c.Cm_delta_e * (Q * S * cbar) / Iy;                        // A.8
  d.Z_delta_e = -c.CL_delta_e * Q * S / m;                                 // A.9
  return d;
}

// Eq. 4.6-4.7: x = [alpha, q], u = delta_e (body sign),
//   A = [[Z_alpha/u0, 1], [M_alpha + M_alpha_dot Z_alpha/u0, M_q + M_alpha_dot]]
//   B = [Z_delta_e/u0; M_delta_e + M_alpha_dot Z_delta_e/u0]
// written into row-major a[4] and b[2].
template <class T>
void short_period_matrices(const DimensionalTerms<T>& d, double u0, T a[4], T b[2]) {
  const T Za_u0 = d.Z_alpha / u0;
  const T Zde_u0 = d.Z_delta_e / u0;
  a[0] = Za_u0;
  a[1] = T(1.0);
  a[2] = d.M_alpha + d.M_alpha_dot * Za_u0;
  a[3] = d.M_q + d.M_alpha_dot;
  b[0] = Zde_u0;
  b[1] = d.M_delta_e + d.M_alpha_dot * Zde_u0;
}

// Normal load factor at the centre of gravity, g, positive up (a pull-up
// reads positive, as n_z_alpha does in eq. A.12 and Table A.2): with the
// body z acceleration a_z = u0 (alpha_dot - q) (small perturbations from
// level trim; Nelson), n_z = -a_z / g = (u0/g)(q - alpha_dot) = (u0/g) gamma_dot,
// the change from trim. In the short period alpha_dot - q = (Z_alpha alpha +
// Z_delta_e delta_e)/u0, so n_z = -(Z_alpha alpha + Z_delta_e delta_e)/g and
// n_z_alpha = -Z_alpha/g = u0/(g T_theta2) (eq. A.12). g is the thesis's 32.2 ft/s^2.
template <class T>
T normal_load_factor_g(double u0, const T& q, const T& alpha_dot) {
  return (u0 / units::g_m_s2) * (q - alpha_dot);
}

}  // namespace reckon::airframe
