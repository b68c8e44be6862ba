#include "stats/chi_square.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "stats/welch.h"

namespace reckon::stats {

ChiSquareMethod parse_chi_square_method(const std::string& text) {
  if (text == "two-sample" || text == "two_sample") return ChiSquareMethod::two_sample;
  if (text == "homogeneity") return ChiSquareMethod::homogeneity;
  if (text == "welch-sum" || text == "welch_sum") return ChiSquareMethod::welch_sum;
  throw InputError("method", "'" + text + "'", "expected 'two-sample', 'homogeneity' or 'welch-sum'");
}

const char* to_string(ChiSquareMethod m) {
  switch (m) {
    case ChiSquareMethod::two_sample: return "two-sample";
    case ChiSquareMethod::homogeneity: return "homogeneity";
    default: return "welch-sum";
  }
}

namespace {

void finish(ChiSquareResult& r) {
  if (!r.statistic || !r.df) return;
  boost::math::chi_squared dist(*r.df);
  r.p_value = std::isinf(*r.statistic) ? 0.0 : boost::math::cdf(boost::math::complement(dist, *r.statistic));
  r.critical = boost::math::quantile(dist, 1 - r.alpha);
  r.significant = *r.p_value < r.alpha;
}

void check_alpha(double alpha) {
  if (!(alpha > 0 && alpha < 1)) throw InputError("alpha", format_number(alpha), "must lie strictly between 0 and 1");
}

// Pearson sum over an r x c table; contributions summed per column.
void pearson(const std::vector<std::vector<double>>& t, ChiSquareResult& r) {
  const std::size_t rows = t.size(), cols = t.front().size();
  std::vector<double> rs(rows, 0), cs(cols, 0);
  double total = 0;
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      if (!(t[i][j] >= 0) || !std::isfinite(t[i][j]))
        throw InputError("count", format_number(t[i][j]), "chi-square cells must be finite and non-negative");
      rs[i] += t[i][j], cs[j] += t[i][j], total += t[i][j];
    }
  for (std::size_t j = 0; j < cols; ++j)
    if (cs[j] == 0) {
      r.note = "level " + std::to_string(j + 1) + " has a zero total: expected count zero, chi-square undefined";
      return;
    }
  double x2 = 0;
  r.contributions.assign(cols, 0.0);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      const double e = rs[i] * cs[j] / total;
      const double c = (t[i][j] - e) * (t[i][j] - e) / e;
      x2 += c;
      *r.contributions[j] += c;
    }
  r.statistic = x2;
  r.df = static_cast<double>((rows - 1) * (cols - 1));
}

}  // namespace

ChiSquareResult chi_square_independence(const std::vector<std::vector<double>>& table, double alpha) {
  check_alpha(alpha);
  if (table.size() < 2 || table.front().size() < 2)
    throw InputError("table", std::to_string(table.size()) + " rows", "needs at least 2 x 2 cells");
  for (const auto& row : table)
    if (row.size() != table.front().size()) throw InputError("table", "ragged rows", "every row needs the same length");
  ChiSquareResult r;
  r.alpha = alpha;
  r.levels = table.front().size();
  for (const auto& row : table)
    for (double v : row)
      if (v < 0) throw InputError("count", format_number(v), "chi-square cells must be non-negative");
  std::vector<double> rs(table.size(), 0);
  for (std::size_t i = 0; i < table.size(); ++i)
    for (double v : table[i]) rs[i] += v;
  for (std::size_t i = 0; i < table.size(); ++i)
    if (rs[i] == 0) {
      r.note = "row " + std::to_string(i + 1) + " has a zero total: chi-square undefined";
      return r;
    }
  pearson(table, r);
  finish(r);
  return r;
}

ChiSquareResult chi_square_compare(const std::vector<ChiSquareLevel>& levels, ChiSquareMethod method, double alpha) {
  check_alpha(alpha);
  ChiSquareResult r;
  r.method = method;
  r.alpha = alpha;
  r.levels = levels.size();
  if (levels.size() < 2) {
    r.note = "needs at least two levels (T = " + std::to_string(levels.size()) + ")";
    return r;
  }
  for (const auto& l : levels)
    if (l.a.empty() || l.b.empty()) {
      r.note = "level " + l.level + " has no values in one group";
      return r;
    }
  if (method == ChiSquareMethod::two_sample) {
    double x2 = 0;
    std::size_t bins = 0;
    for (const auto& l : levels) {
      double ra = 0, sb = 0;
      for (double v : l.a) ra += v;
      for (double v : l.b) sb += v;
      for (double v : l.a) if (v < 0) throw InputError("value", format_number(v), "the two-sample chi-square needs non-negative values");
      for (double v : l.b) if (v < 0) throw InputError("value", format_number(v), "the two-sample chi-square needs non-negative values");
      if (l.a.size() != l.b.size()) {  // compare as if both had the mean N
        const double n = (static_cast<double>(l.a.size()) + static_cast<double>(l.b.size())) / 2;
        ra *= n / static_cast<double>(l.a.size());
        sb *= n / static_cast<double>(l.b.size());
      }
      if (ra + sb == 0) {
        r.contributions.push_back(std::nullopt);
        continue;
      }
      const double c = (ra - sb) * (ra - sb) / (ra + sb);
      r.contributions.push_back(c);
      x2 += c;
      ++bins;
    }
    if (bins == 0) {
      r.note = "every level has zero totals: chi-square undefined";
      return r;
    }
    r.statistic = x2;
    r.df = static_cast<double>(bins);
  } else if (method == ChiSquareMethod::homogeneity) {
    std::vector<std::vector<double>> t(2, std::vector<double>(levels.size(), 0.0));
    for (std::size_t j = 0; j < levels.size(); ++j) {
      if (levels[j].a.empty() || levels[j].b.empty()) {
        r.note = "level " + levels[j].level + " has no values in one group";
        return r;
      }
      for (double v : levels[j].a) t[0][j] += v;
      for (double v : levels[j].b) t[1][j] += v;
    }
    if (t[0] == std::vector<double>(levels.size(), 0.0) || t[1] == std::vector<double>(levels.size(), 0.0)) {
      r.note = "a group total is zero: chi-square undefined";
      return r;
    }
    pearson(t, r);
  } else {
    double x2 = 0;
    std::size_t used = 0;
    for (const auto& l : levels) {
      WelchResult w = welch_t_test(l.a, l.b, alpha);
      if (w.t) {
        r.contributions.push_back(*w.t * *w.t);
        x2 += *w.t * *w.t;
        ++used;
      } else if (w.p_value && *w.p_value == 0.0) {
        r.contributions.push_back(std::numeric_limits<double>::infinity());
        x2 = std::numeric_limits<double>::infinity();
        ++used;
      } else {
        r.contributions.push_back(std::nullopt);  // 0/0 level: carries no evidence
      }
    }
    if (used == 0) {
      r.note = "no level has a defined t statistic";
      return r;
    }
    r.statistic = x2;
    r.df = static_cast<double>(used);
  }
  finish(r);
  if (levels.size() < kThesisMinimumLevels) {
    if (!r.note.empty()) r.note += "; ";
    r.note += "T = " + std::to_string(levels.size()) + " < 5 levels: the thesis did not use chi-square below T = 5";
  }
  return r;
}

}  // namespace reckon::stats
