#include "studies/stats_json.h"

#include <cmath>

#include "common/number.h"

namespace reckon::studies {

nlohmann::json key_value(const std::string& text) {
  if (const std::optional<double> v = to_finite_number(text)) {
    if (*v == std::floor(*v) && std::fabs(*v) < 1e15) return static_cast<long long>(*v);  // 33, not 33.0
    return *v;
  }
  return text;
}

nlohmann::json key_json(const stats::Sample& s) {
  nlohmann::json k = nlohmann::json::object();
  for (const auto& col : s.key_order) k[col] = key_value(s.key.at(col));
  return k;
}

nlohmann::json fit_json(const stats::LinearFit& f, double alpha) {
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& t : f.terms) {
    nlohmann::json j{{"term", t.name}, {"coefficient", t.coefficient}, {"std_error", opt(t.std_error)},
                     {"t", opt(t.t)}, {"p_value", opt(t.p_value)}};
    j["significant"] = t.p_value ? nlohmann::json(*t.p_value < alpha) : nlohmann::json(nullptr);
    if (!t.p_value) j["undefined"] = "no residual variance or no residual degrees of freedom";
    terms.push_back(j);
  }
  return {{"terms", terms},        {"n", f.n},           {"residual_df", f.residual_df},
          {"sse", f.sse},          {"sigma", opt(f.sigma)}, {"r_squared", opt(f.r_squared)},
          {"adj_r_squared", opt(f.adj_r_squared)}};
}

}  // namespace reckon::studies
