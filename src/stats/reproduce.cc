#include "stats/reproduce.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/error.h"
#include "stats/descriptive.h"

namespace reckon::stats {

const char* to_string(Agreement a) {
  switch (a) {
    case Agreement::exact: return "exact";
    case Agreement::within_rounding: return "within_rounding";
    case Agreement::not_reproducible: return "not_reproducible";
    default: return "differs";
  }
}

int printed_decimals(const std::string& text) {
  const auto dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

Agreement compare_printed(double ours, double published, int decimals) {
  const double unit = std::pow(10.0, -decimals);
  const double d = std::fabs(ours - published);
  if (d <= 0.5 * unit * (1 + 1e-9) + 1e-12) return Agreement::exact;
  if (d <= 1.5 * unit) return Agreement::within_rounding;
  return Agreement::differs;
}

std::size_t StatsReproduction::count_values(Agreement a) const {
  std::size_t n = 0;
  for (const auto& t : tables)
    for (const auto& v : t.values) n += v.agreement == a;
  return n;
}

std::size_t StatsReproduction::count_terms(Agreement a) const {
  std::size_t n = 0;
  for (const auto& m : models)
    for (const auto& t : m.terms) n += t.agreement == a;
  return n;
}

namespace {

bool same_number(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return a == b;
  return std::strtod(a.c_str(), nullptr) == std::strtod(b.c_str(), nullptr);
}

// A confidence bound that does not reproduce: does a t value from the printed
// three-decimal table for another df give it?
std::string explain_ci(const Descriptive& d, bool lower, double published, int decimals) {
  if (!d.std || !d.t) return "";
  const double se = *d.std / std::sqrt(static_cast<double>(d.n));
  for (int df = 1; df <= 30; ++df) {
    const double t = t_quantile(0.95, df, TConvention::printed_table);
    const double bound = lower ? *d.mean - t * se : *d.mean + t * se;
    if (compare_printed(bound, published, decimals) == Agreement::exact && df != static_cast<int>(d.n) - 1) {
      char buf[400];
      std::snprintf(buf, sizeof buf,
                    "the printed %s bound uses t = %.3f (df = %d) instead of t = %.3f (df = %zu for N = %zu); "
                    "the raw data give %.4f",
                    lower ? "lower" : "upper", t, df, *d.t, d.n - 1, d.n, lower ? *d.lower_ci : *d.upper_ci);
      return buf;
    }
  }
  return "";
}

DescriptiveReproduction reproduce_table(const std::filesystem::path& dir, const DescriptiveTableSpec& spec) {
  DescriptiveReproduction out;
  out.spec = spec;
  const Table published = read_table((dir / spec.published_file).string());
  const Table raw = load_raw_table(dir, spec.raw_file);
  std::vector<std::string> by;
  if (!spec.session_column.empty()) by.push_back(spec.session_column);
  if (!spec.key_column.empty()) by.push_back(spec.key_column);
  const auto samples = split_samples(raw, spec.value_column, by, spec.grouping);

  const std::size_t gc = published.column("group"), tc = published.column("tau_ms");
  static const std::vector<std::string> stats = {"n", "mean", "min", "max", "std", "lower_ci", "upper_ci"};
  for (std::size_t r = 0; r < published.rows.size(); ++r) {
    const std::string& group = published.text(r, gc);
    const std::string& key = published.text(r, tc);
    const Sample* match = nullptr;
    for (const auto& s : samples) {
      std::string label = s.group;
      if (!spec.session_column.empty()) label = "Session " + s.key.at(spec.session_column);
      const bool key_ok = spec.key_column.empty() || same_number(s.key.at(spec.key_column), key);
      if (label == group && key_ok) match = &s;
    }
    const Descriptive d = match ? describe(match->values) : Descriptive{};
    for (const auto& stat : stats) {
      ValueComparison v;
      v.table = spec.id, v.group = group, v.key = key, v.statistic = stat;
      v.published_text = published.text(r, published.column(stat));
      v.published = std::strtod(v.published_text.c_str(), nullptr);
      v.decimals = printed_decimals(v.published_text);
      if (!match) {
        v.reason = "no raw rows for this group and delay";
        out.values.push_back(v);
        continue;
      }
      if (stat == "n") v.ours = static_cast<double>(d.n);
      else if (stat == "mean") v.ours = d.mean;
      else if (stat == "min") v.ours = d.min;
      else if (stat == "max") v.ours = d.max;
      else if (stat == "std") v.ours = d.std;
      else if (stat == "lower_ci") v.ours = d.lower_ci;
      else v.ours = d.upper_ci;
      if (!v.ours) {
        v.reason = d.undefined;
        out.values.push_back(v);
        continue;
      }
      v.difference = *v.ours - v.published;
      v.agreement = compare_printed(*v.ours, v.published, v.decimals);
      if (v.agreement == Agreement::within_rounding)
        v.reason = "last printed digit differs by one: the raw values carry only the printed decimals";
      if (v.agreement == Agreement::differs && (stat == "lower_ci" || stat == "upper_ci")) {
        v.reason = explain_ci(d, stat == "lower_ci", v.published, v.decimals);
        if (!v.reason.empty()) v.agreement = Agreement::not_reproducible;
      }
      out.values.push_back(v);
    }
  }
  return out;
}

std::string format_coef(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

ModelReproduction reproduce_model(const std::filesystem::path& dir, const ResponseSurfaceSpec& spec) {
  ModelReproduction m;
  m.spec = spec;
  const Table raw = load_raw_table(dir, spec.raw_file);
  RsmOptions opt;
  for (const auto& f : spec.factors) opt.factors.push_back(parse_factor(f));
  for (const auto& i : spec.interactions) opt.interactions.push_back(split_list(i, '*'));
  for (const auto& b : spec.blocks) opt.blocks.push_back(parse_factor(b));
  m.selection = fit_response_surface(raw, spec.response, opt);
  for (std::size_t j = 1 + opt.blocks.size(); j < m.selection.best.terms.size(); ++j)
    m.selected_terms.push_back(m.selection.best.terms[j].name);
  for (const auto& p : spec.published)
    if (p.name != "intercept") m.published_terms.push_back(p.name);
  auto a = m.selected_terms, b = m.published_terms;
  std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
  m.same_terms = a == b;

  // Refit exactly the published terms (same coding) to compare coefficients.
  RsmOptions refit;
  refit.select = false;
  refit.blocks = opt.blocks;
  for (const auto& name : m.published_terms)
    for (const auto& f : opt.factors)
      if (f.column == name) refit.factors.push_back(f);
  const RsmResult r = fit_response_surface(raw, spec.response, refit);
  double intercept = r.full.terms[0].coefficient;
  std::vector<std::pair<std::string, double>> slopes;
  for (std::size_t j = 1 + refit.blocks.size(); j < r.full.terms.size(); ++j) {
    const std::string& name = r.full.terms[j].name;
    double b_coded = r.full.terms[j].coefficient;
    double slope = b_coded;
    for (const auto& nat : spec.natural)
      if (nat.column == name) {
        // derivative x = N (1 + pct/100) and coded c = (pct - C) / H give
        // y = b0 - b (100 + C) / H + 100 b / (N H) x.
        const FactorCoding& c = r.codings[j - 1];
        slope = 100.0 * b_coded / (nat.nominal * c.half_range);
        intercept -= b_coded * (100.0 + c.centre) / c.half_range;
      }
    slopes.emplace_back(name, slope);
  }
  m.ours_printed = spec.response + " = " + format_coef(intercept, 4);
  for (const auto& p : spec.published) {
    TermComparison t;
    t.name = p.name, t.published = p.coefficient, t.decimals = p.decimals;
    if (p.name == "intercept") t.ours = intercept;
    for (const auto& [n, s] : slopes)
      if (n == p.name) t.ours = s;
    t.difference = t.ours - t.published;
    t.agreement = compare_printed(t.ours, t.published, t.decimals);
    if (t.agreement == Agreement::differs && p.name == "intercept" && !spec.natural.empty())
      t.reason =
          "the slope reproduces but no model of the eight candidate terms, with the coding and the nominal "
          "derivative of Appendix G, gives the printed intercept; the mean response is " +
          format_coef(r.full.terms[0].coefficient, 4);
    m.terms.push_back(t);
  }
  for (const auto& [n, s] : slopes) {
    std::string sym = n;
    for (const auto& nat : spec.natural)
      if (nat.column == n) sym = nat.symbol;
    if (n == "group") sym = "RP";
    if (n == "task") sym = "TASK";
    m.ours_printed += (s < 0 ? " - " : " + ") + format_coef(std::fabs(s), 4) + " " + sym;
  }
  return m;
}

}  // namespace

StatsReproduction reproduce_stats(const std::filesystem::path& dir) {
  StatsReproduction out;
  for (const auto& spec : descriptive_tables()) out.tables.push_back(reproduce_table(dir, spec));
  for (const auto& spec : response_surface_models()) out.models.push_back(reproduce_model(dir, spec));
  return out;
}

}  // namespace reckon::stats
