#include "compensate/sensitivity.h"

#include <cmath>
#include <numbers>

#include "airframe/literal_factors.h"
#include "common/error.h"

namespace reckon::compensate {

namespace {
void require_fraction(double f) {
  if (!std::isfinite(f) || f <= 0 || f >= 1) throw InputError("fraction", format_number(f), "must be in (0, 1)");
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
      out.push_back({names[p], k, a.pilot_model()});
    }
  return out;
}

std::vector<PerturbedModel> derivative_perturbations(const airframe::Aircraft& ac, double f) {
  require_fraction(f);
  std::vector<PerturbedModel> out;
  if (!ac.stability_derivatives || !ac.mass_properties || !ac.geometry) return out;
  const char* names[] = {"Cm_alpha", "Cm_q", "Cm_delta_e"};
  for (int p = 0; p < 3; ++p)
    for (double k : {1 - f, 1 + f}) {
      airframe::NondimensionalDerivatives c = *ac.stability_derivatives;
      double* field[] = {&c.Cm_alpha, &c.Cm_q, &c.Cm_delta_e};
      *field[p] *= k;
      airframe::Aircraft a = ac;
      a.stability_derivatives = c;
      a.derivatives = airframe::dimensional_derivatives(c, *ac.mass_properties, *ac.geometry, ac.flight_condition);
      out.push_back({names[p], k, a.pilot_model()});
    }
  return out;
}

LoopMetrics loop_metrics(const lti::DelayedSystem& loop) {
  std::vector<double> w;
  for (int i = 0; i <= 1600; ++i) w.push_back(0.01 * std::pow(10.0, i / 400.0));
  const lti::Bode b = loop.bode(w);
  LoopMetrics m;
  auto crossing = [&](double level) -> std::optional<double> {
    for (std::size_t i = 1; i < w.size(); ++i)
      if (b.phase_deg[i - 1] > level && b.phase_deg[i] <= level) {
        const double t = (level - b.phase_deg[i - 1]) / (b.phase_deg[i] - b.phase_deg[i - 1]);
        return std::exp(std::log(w[i - 1]) + t * (std::log(w[i]) - std::log(w[i - 1])));
      }
    return std::nullopt;
  };
  m.omega_180_rad_s = crossing(-180.0);
  m.omega_bw_phase_rad_s = crossing(-135.0);
  if (m.omega_180_rad_s) {
    const double w2 = 2 * *m.omega_180_rad_s;
    const lti::Bode b2 = loop.bode({0.01, w2});
    m.tau_p_s = -(b2.phase_deg[1] + 180.0) / (180.0 / std::numbers::pi * w2);  // eq. 2.14
  }
  return m;
}

double max_phase_error_deg(const lti::DelayedSystem& loop, const lti::DelayedSystem& ref, double lo, double hi) {
  std::vector<double> w;
  for (int i = 0; i < 50; ++i) w.push_back(lo * std::pow(hi / lo, i / 49.0));
  const lti::Bode a = loop.bode(w), b = ref.bode(w);
  double worst = 0;
  for (std::size_t i = 0; i < w.size(); ++i) worst = std::max(worst, std::abs(a.phase_deg[i] - b.phase_deg[i]));
  return worst;
}

}  // namespace reckon::compensate
