#include "identify/mismatch.h"

#include <cmath>
#include <string>

#include "common/error.h"

namespace reckon::identify {

double mismatch_cost(const std::vector<FrequencyPoint>& higher, const std::vector<FrequencyPoint>& lower) {
  RECKON_DEMAND(higher.size() == lower.size() && !higher.empty(), "mismatch on differing grids");
  double sum = 0.0;
  for (std::size_t i = 0; i < higher.size(); ++i) {
    const double dg = higher[i].gain_db - lower[i].gain_db;
    const double dphi = higher[i].phase_deg - lower[i].phase_deg;
    sum += dg * dg + kMismatchPhaseWeight * dphi * dphi;
  }
  return 20.0 / static_cast<double>(higher.size()) * sum;
}

std::vector<double> log_spaced(double w_min_rad_s, double w_max_rad_s, int n) {
  if (!(w_min_rad_s > 0.0) || !std::isfinite(w_min_rad_s))
    throw InputError("loes.w_min_rad_s", format_number(w_min_rad_s), "must be positive and finite");
  if (!(w_max_rad_s > w_min_rad_s) || !std::isfinite(w_max_rad_s))
    throw InputError("loes.w_max_rad_s", format_number(w_max_rad_s), "must be finite and above w_min_rad_s");
  if (n < 2) throw InputError("loes.points", std::to_string(n), "at least 2 frequencies are needed");
  std::vector<double> w(static_cast<std::size_t>(n));
  const double l0 = std::log10(w_min_rad_s), l1 = std::log10(w_max_rad_s);
  for (int i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = std::pow(10.0, l0 + (l1 - l0) * i / (n - 1));
  return w;
}

}  // namespace reckon::identify
