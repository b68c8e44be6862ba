#include "airframe/derivatives.h"

#include "airframe/short_period_terms.h"
#include "airframe/validate.h"

namespace reckon::airframe {

DimensionalDerivatives dimensional_derivatives(const NondimensionalDerivatives& c,
                                               const MassProperties& mass, const Geometry& geometry,
                                               const FlightCondition& flight) {
  require_positive(mass.mass_kg, "mass");
  require_positive(mass.Iyy_kg_m2, "Iyy");
  require_positive(geometry.wing_area_m2, "wing_area");
  require_positive(geometry.chord_m, "chord");
  require_positive(flight.airspeed_m_s, "airspeed");
  require_positive(flight.dynamic_pressure_pa, "dynamic_pressure");
  require_finite(c.CL_alpha, "CL_alpha");
  require_finite(c.CD0, "CD0");
  require_finite(c.CL_delta_e, "CL_delta_e");
  require_finite(c.Cm_alpha, "Cm_alpha");
  require_finite(c.Cm_alpha_dot, "Cm_alpha_dot");
  require_finite(c.Cm_q, "Cm_q");
  require_finite(c.Cm_delta_e, "Cm_delta_e");

  const double Q = flight.dynamic_pressure_pa;
  const double S = geometry.wing_area_m2;
  const double cbar = geometry.chord_m;
  const double u0 = flight.airspeed_m_s;
  const double m = mass.mass_kg;
  const double Iy = mass.Iyy_kg_m2;

  const DimensionalTerms<double> t = dimensional_terms<double>(
      {c.CL_alpha, c.CD0, c.CL_delta_e, c.Cm_alpha, c.Cm_alpha_dot, c.Cm_q, c.Cm_delta_e}, Q, S, cbar, u0, m, Iy);
  DimensionalDerivatives d;
  d.u0_m_s = u0;
  d.M_q_per_s = t.M_q;                  // A.4
  d.M_alpha_dot_per_s = t.M_alpha_dot;  // A.5
  d.Z_alpha_m_s2 = t.Z_alpha;           // A.6
  d.M_alpha_per_s2 = t.M_alpha;         // A.7
  d.M_delta_e_per_s2 = t.M_delta_e;     // A.8
  d.Z_delta_e_m_s2 = t.Z_delta_e;       // A.9
  return d;
}

void validate(const DimensionalDerivatives& d, const std::string& prefix) {
  require_positive(d.u0_m_s, prefix + ".airspeed");
  require_finite(d.Z_alpha_m_s2, prefix + ".Z_alpha");
  require_finite(d.Z_delta_e_m_s2, prefix + ".Z_delta_e");
  require_finite(d.M_alpha_per_s2, prefix + ".M_alpha");
  require_finite(d.M_alpha_dot_per_s, prefix + ".M_alpha_dot");
  require_finite(d.M_q_per_s, prefix + ".M_q");
  require_finite(d.M_delta_e_per_s2, prefix + ".M_delta_e");
}

}  // namespace reckon::airframe
