#include "compensate/sensitivity.h"

#include <cmath>

#include "airframe/literal_factors.h"
#include "common/error.h"

namespace reckon::compensate {

namespace {
void require_fraction(double f) {
  if (!std::isfinite(f) || f <= 0 || f >= 1) throw InputError("fraction", format_number(f), "must be in (0, 1)");
}

bool has_stability_derivatives(const airframe::Aircraft& ac) {
  return ac.stability_derivatives && ac.mass_properties && ac.geometry;
}

// The aircraft with Cm_alpha, Cm_q, Cm_delta_e scaled by k[0..2], its
// dimensional derivatives recomputed (eq. A.4-A.8).
airframe::Aircraft scaled_cm(const airframe::Aircraft& ac, const double k[3]) {
  airframe::NondimensionalDerivatives c = *ac.stability_derivatives;
  c.Cm_alpha *= k[0];
  c.Cm_q *= k[1];
  c.Cm_delta_e *= k[2];
  airframe::Aircraft a = ac;
  a.stability_derivatives = c;
  a.derivatives = airframe::dimensional_derivatives(c, *ac.mass_properties, *ac.geometry, ac.flight_condition);
  return a;
}
}  // namespace

std::vector<PerturbedModel> literal_factor_perturbations(const airframe::Aircraft& ac, double f) {
  require_fraction(f);
  const airframe::LiteralFactors lf = ac.literal_factors();
  std::vector<PerturbedModel> out;
  const char* names[] = {"omega_sp", "zeta_sp", "T_theta2", "K_theta"};
  for (int p = 0; p < 4; ++p)
    for (double k : {1 - f, 1 + f}) {
      airframe::LiteralFactors l = lf;
      double* field[] = {&l.omega_sp_rad_s, &l.zeta_sp, &l.T_theta2_s, &l.K_theta};
      *field[p] *= k;
      airframe::Aircraft a = ac;
      a.derivatives = airframe::equivalent_derivatives(l, ac.derivatives.u0_m_s);
      out.push_back({names[p], {k}, a, a.pilot_model()});
    }
  return out;
}

std::vector<PerturbedModel> derivative_perturbations(const airframe::Aircraft& ac, double f) {
  require_fraction(f);
  std::vector<PerturbedModel> out;
  if (!has_stability_derivatives(ac)) return out;
  const char* names[] = {"Cm_alpha", "Cm_q", "Cm_delta_e"};
  for (int p = 0; p < 3; ++p)
    for (double k : {1 - f, 1 + f}) {
      double ks[3] = {1, 1, 1};
      ks[p] = k;
      const airframe::Aircraft a = scaled_cm(ac, ks);
      out.push_back({names[p], {k}, a, a.pilot_model()});
    }
  return out;
}

PerturbedModel moment_derivative_perturbation(const airframe::Aircraft& ac,
                                              const std::vector<std::pair<std::string, double>>& fractions) {
  if (!has_stability_derivatives(ac))
    throw InputError("perturbation", ac.name,
                     "needs an aircraft given by stability derivatives (the fractions scale Cm_alpha, Cm_q, Cm_delta_e)");
  const char* names[] = {"Cm_alpha", "Cm_q", "Cm_delta_e"};
  double ks[3] = {1, 1, 1};
  std::string parameter;
  std::vector<double> factors;
  for (const auto& [name, f] : fractions) {
    int i = 0;
    while (i < 3 && name != names[i]) ++i;
    if (i == 3) throw InputError("perturbation." + name, format_number(f), "must be Cm_alpha, Cm_q or Cm_delta_e");
    if (!(f > -1 && f < 1)) throw InputError("perturbation." + name, format_number(f), "must be a fraction in (-1, 1)");
    ks[i] = 1 + f;
    parameter += (parameter.empty() ? "" : ",") + name;
    factors.push_back(1 + f);
  }
  const airframe::Aircraft a = scaled_cm(ac, ks);
  return {parameter, factors, a, a.pilot_model()};
}

std::vector<PerturbedModel> table_d4_perturbations(const airframe::Aircraft& ac, double f) {
  require_fraction(f);
  std::vector<PerturbedModel> out;
  if (!has_stability_derivatives(ac)) return out;
  for (int bits = 0; bits < 8; ++bits) {
    const double ks[3] = {bits & 4 ? 1 + f : 1 - f, bits & 2 ? 1 + f : 1 - f, bits & 1 ? 1 + f : 1 - f};
    const airframe::Aircraft a = scaled_cm(ac, ks);
    out.push_back({"Cm_alpha,Cm_q,Cm_delta_e", {ks[0], ks[1], ks[2]}, a, a.pilot_model()});
  }
  return out;
}

}  // namespace reckon::compensate
