#include "studies/stats_json.h"

#include <cmath>

#include "common/number.h"
#include "studies/json.h"

namespace reckon::studies {

using nlohmann::json;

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


namespace {

json value_json(const stats::ValueComparison& v) {
  json j{{"group", v.group},
         {"key", v.key.empty() ? json(nullptr) : key_value(v.key)},
         {"statistic", v.statistic},
         {"published", v.published},
         {"published_text", v.published_text},
         {"ours", opt(v.ours)},
         {"difference", opt(v.difference)},
         {"agreement", stats::to_string(v.agreement)}};
  if (!v.reason.empty()) j["reason"] = v.reason;
  return j;
}

}  // namespace

json stats_reproduction_json(const stats::StatsReproduction& r, const std::filesystem::path& dir,
                             const std::vector<stats::FigureFile>& figures) {
  std::size_t values = 0;
  for (const auto& t : r.tables) values += t.values.size();
  std::size_t n_terms = 0, same_terms = 0;
  for (const auto& m : r.models) n_terms += m.terms.size(), same_terms += m.same_terms;
  json summary{{"descriptive_values", values},
               {"exact", r.count_values(stats::Agreement::exact)},
               {"within_rounding", r.count_values(stats::Agreement::within_rounding)},
               {"not_reproducible", r.count_values(stats::Agreement::not_reproducible)},
               {"differs", r.count_values(stats::Agreement::differs)},
               {"model_coefficients", n_terms},
               {"model_coefficients_exact", r.count_terms(stats::Agreement::exact)},
               {"model_coefficients_differ", r.count_terms(stats::Agreement::differs)},
               {"models", r.models.size()},
               {"models_with_same_terms", same_terms}};
  json tables = json::array();
  for (const auto& t : r.tables) {
    json vals = json::array();
    for (const auto& v : t.values) vals.push_back(value_json(v));
    tables.push_back({{"table", t.spec.id}, {"title", t.spec.title}, {"raw", t.spec.raw_file},
                      {"published_file", t.spec.published_file}, {"values", vals}});
  }
  json models = json::array();
  for (const auto& m : r.models) {
    json terms = json::array();
    for (const auto& t : m.terms) {
      json j{{"term", t.name}, {"published", t.published}, {"ours", t.ours}, {"difference", t.difference},
             {"agreement", stats::to_string(t.agreement)}};
      if (!t.reason.empty()) j["reason"] = t.reason;
      terms.push_back(j);
    }
    models.push_back({{"equation", m.spec.id}, {"raw", m.spec.raw_file}, {"response", m.spec.response},
                      {"published_model", m.spec.printed}, {"ours", m.ours_printed},
                      {"published_terms", m.published_terms}, {"selected_terms", m.selected_terms},
                      {"blocks", m.selection.blocks}, {"same_terms", m.same_terms}, {"terms", terms},
                      {"best", fit_json(m.selection.best, 0.10)}});
  }
  json figs = json::array();
  for (const auto& f : figures) {
    json files = json::array();
    for (const auto& p : f.files) files.push_back(p.string());
    figs.push_back({{"figure", f.figure}, {"title", f.title}, {"files", files}});
  }
  return {{"data_dir", dir.string()}, {"descriptive", tables}, {"models", models}, {"figures", figs},
          {"summary", summary}};
}

}  // namespace reckon::studies
