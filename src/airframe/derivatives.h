#pragma once
// Nondimensional stability derivatives + mass, inertia, geometry and flight
// condition -> dimensional derivatives (thesis eq. A.4-A.9, after Nelson).
//
// Sign convention (body axes, Nelson): alpha and theta positive nose up, q
// positive nose-up rate, Z positive down, elevator delta_e positive trailing
// edge DOWN. A conventional aircraft therefore has C_m_delta_e < 0 and
// M_delta_e < 0: positive elevator pitches the nose down, so theta/delta_e has
// a negative gain. The pilot's sign (aft stick = nose up) is applied only in
// Aircraft::pilot_model() (see aircraft.h).
//
// All quantities SI and radians; derivatives are per radian of the angle
// (C_m_q and C_m_alpha_dot per radian of q cbar/(2 u0) and alpha_dot
// cbar/(2 u0), the usual nondimensional rates).

#include <string>

namespace reckon::airframe {

struct NondimensionalDerivatives {
  double CL_alpha = 0.0;      // 1/rad
  double CD0 = 0.0;           // drag at zero lift; enters Z_alpha (eq. A.6)
  double CL_delta_e = 0.0;    // 1/rad
  double Cm_alpha = 0.0;      // 1/rad
  double Cm_alpha_dot = 0.0;  // 1/rad (of alpha_dot cbar / 2u0)
  double Cm_q = 0.0;          // 1/rad (of q cbar / 2u0)
  double Cm_delta_e = 0.0;    // 1/rad
};

struct MassProperties {
  double mass_kg = 0.0;
  double Iyy_kg_m2 = 0.0;  // pitch moment of inertia
};

struct Geometry {
  double wing_area_m2 = 0.0;  // S
  double chord_m = 0.0;       // mean aerodynamic chord cbar
  double span_m = 0.0;        // b (informational; not used longitudinally)
};

struct FlightCondition {
  double airspeed_m_s = 0.0;         // u0, true airspeed of the trim point
  double dynamic_pressure_pa = 0.0;  // Q
};

// Dimensional short-period derivatives (Nelson's notation). Z terms are
// accelerations per radian (m/s^2), M terms angular accelerations.
struct DimensionalDerivatives {
  double u0_m_s = 0.0;
  double Z_alpha_m_s2 = 0.0;      // per rad
  double Z_delta_e_m_s2 = 0.0;    // per rad
  double M_alpha_per_s2 = 0.0;    // per rad
  double M_alpha_dot_per_s = 0.0;
  double M_q_per_s = 0.0;
  double M_delta_e_per_s2 = 0.0;  // per rad
};

// Eq. A.4-A.9:
//   M_q         = Cm_q cbar/(2u0) Q S cbar / Iy             (A.4)
//   M_alpha_dot = Cm_alpha_dot Q S cbar^2 / (2 u0 Iy)       (A.5)
//   Z_alpha     = -(CL_alpha + CD0) Q S / m                 (A.6)
//   M_alpha     = Cm_alpha Q S cbar / Iy                    (A.7)
//   M_delta_e   = Cm_delta_e Q S cbar / Iy                  (A.8)
//   Z_delta_e   = -CL_delta_e Q S / m                       (A.9)
// Throws InputError for a non-positive or non-finite mass, inertia, area,
// chord, airspeed or dynamic pressure, or a non-finite derivative.
DimensionalDerivatives dimensional_derivatives(const NondimensionalDerivatives& c,
                                               const MassProperties& mass, const Geometry& geometry,
                                               const FlightCondition& flight);

// Throws InputError naming the field when a derivative set is not usable
// (non-finite entry, u0 <= 0).
void validate(const DimensionalDerivatives& d, const std::string& prefix = "dimensional_derivatives");

}  // namespace reckon::airframe
