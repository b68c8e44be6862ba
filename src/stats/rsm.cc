#include "stats/rsm.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.h"
#include "common/number.h"
#include "stats/groups.h"

namespace reckon::stats {

FactorSpec parse_factor(const std::string& text) {
  FactorSpec f;
  const auto colon = text.find(':');
  f.column = text.substr(0, colon);
  if (f.column.empty()) throw InputError("factors", "'" + text + "'", "empty factor name");
  if (colon != std::string::npos) {
    f.levels = split_list(text.substr(colon + 1), '/');
    if (f.levels.size() < 2) throw InputError("factors", "'" + text + "'", "an explicit level order needs two or more levels");
  }
  return f;
}

Selection parse_selection(const std::string& text) {
  if (text == "forward") return Selection::forward;
  if (text == "backward") return Selection::backward;
  if (text == "none") return Selection::none;
  throw InputError("select", "'" + text + "'", "expected forward, backward or none");
}

const char* to_string(Selection s) {
  return s == Selection::forward ? "forward" : s == Selection::backward ? "backward" : "none";
}

std::vector<std::vector<std::string>> parse_interactions(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  for (const auto& item : split_list(text)) {
    auto parts = split_list(item, '*');
    if (parts.size() < 2) throw InputError("interactions", "'" + item + "'", "an interaction is two or more factors joined by '*'");
    out.push_back(parts);
  }
  return out;
}

double FactorCoding::code(const std::string& cell, const Table& t, std::size_t row) const {
  if (numeric) {
    auto v = t.number(row, t.column(column));
    return (*v - centre) / half_range;
  }
  for (std::size_t i = 0; i < levels.size(); ++i)
    if (levels[i] == cell) return levels.size() == 1 ? 0.0 : -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(levels.size() - 1);
  throw InputError(t.source + " row " + std::to_string(row + 2) + " column " + column, "'" + cell + "'",
                   "not one of the factor's levels");
}

namespace {

FactorCoding make_coding(const Table& t, const FactorSpec& spec, const std::vector<std::size_t>& rows) {
  const std::size_t c = t.column(spec.column);
  FactorCoding f;
  f.column = spec.column;
  bool all_numeric = spec.levels.empty();
  double lo = INFINITY, hi = -INFINITY;
  std::vector<std::string> seen;
  for (std::size_t r : rows) {
    const std::string& cell = t.text(r, c);
    if (cell.find_first_not_of(" \t") == std::string::npos)
      throw InputError(t.source + " row " + std::to_string(r + 2) + " column " + spec.column, "''", "empty factor cell");
    if (std::find(seen.begin(), seen.end(), cell) == seen.end()) seen.push_back(cell);
    if (!all_numeric) continue;
    const auto v = to_finite_number(cell);
    if (!v) {
      all_numeric = false;
      continue;
    }
    lo = std::min(lo, *v), hi = std::max(hi, *v);
  }
  if (seen.size() < 2) throw InputError("factors", spec.column, "has a single level: it cannot be an effect");
  if (all_numeric) {
    f.numeric = true;
    f.centre = (hi + lo) / 2;
    f.half_range = (hi - lo) / 2;
    return f;
  }
  f.numeric = false;
  if (!spec.levels.empty()) {
    for (const auto& s : seen)
      if (std::find(spec.levels.begin(), spec.levels.end(), s) == spec.levels.end())
        throw InputError("factors", spec.column + " level '" + s + "'", "missing from the given level order");
    f.levels = spec.levels;
  } else {
    f.levels = seen;
    std::sort(f.levels.begin(), f.levels.end());
  }
  return f;
}

struct Term {
  std::vector<std::size_t> factors;  // indices into codings
  std::string name;
};

bool contains(const Term& big, const Term& small) {
  if (big.factors.size() <= small.factors.size()) return false;
  return std::includes(big.factors.begin(), big.factors.end(), small.factors.begin(), small.factors.end());
}

Eigen::MatrixXd design(const std::vector<Term>& terms, const Eigen::MatrixXd& coded) {
  Eigen::MatrixXd X(coded.rows(), static_cast<Eigen::Index>(terms.size()) + 1);
  X.col(0).setOnes();
  for (std::size_t j = 0; j < terms.size(); ++j) {
    Eigen::VectorXd col = Eigen::VectorXd::Ones(coded.rows());
    for (std::size_t f : terms[j].factors) col.array() *= coded.col(static_cast<Eigen::Index>(f)).array();
    X.col(static_cast<Eigen::Index>(j) + 1) = col;
  }
  return X;
}

LinearFit fit(const std::vector<Term>& terms, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y) {
  std::vector<std::string> names{"intercept"};
  for (const auto& t : terms) names.push_back(t.name);
  return least_squares(design(terms, coded), y, names);
}

}  // namespace

RsmResult fit_response_surface(const Table& table, const std::string& response, const RsmOptions& options) {
  // No factors is allowed: the intercept-only model (the mean), as in F.7.
  if (!(options.alpha > 0 && options.alpha < 1))
    throw InputError("alpha", format_number(options.alpha), "must lie strictly between 0 and 1");
  RsmResult out;
  out.response = response;
  const std::size_t rc = table.column(response);
  // Rows with a response value; an empty response cell is left out.
  std::vector<std::size_t> rows;
  std::vector<double> yv;
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    if (auto v = table.number(r, rc)) rows.push_back(r), yv.push_back(*v);
  // Blocks first, then the factors; both are coded alike.
  std::vector<FactorSpec> all = options.blocks;
  all.insert(all.end(), options.factors.begin(), options.factors.end());
  for (const auto& spec : all) {
    for (const auto& c : out.codings)
      if (c.column == spec.column) throw InputError("factors", spec.column, "given twice");
    out.codings.push_back(make_coding(table, spec, rows));
  }
  const std::size_t n_blocks = options.blocks.size();
  for (const auto& b : options.blocks) out.blocks.push_back(b.column);
  Eigen::MatrixXd coded(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(out.codings.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t f = 0; f < out.codings.size(); ++f) {
      const auto& c = out.codings[f];
      if (c.numeric && !table.number(rows[i], table.column(c.column)))
        throw InputError(table.source + " row " + std::to_string(rows[i] + 2) + " column " + c.column, "''",
                         "empty factor cell");
      coded(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(f)) =
          c.code(table.text(rows[i], table.column(c.column)), table, rows[i]);
    }
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(yv.data(), static_cast<Eigen::Index>(yv.size()));

  auto index_of = [&](const std::string& col) {
    for (std::size_t f = 0; f < out.codings.size(); ++f)
      if (out.codings[f].column == col) return f;
    throw InputError("interactions", col, "is not one of the --factors");
  };
  std::vector<Term> terms;
  for (std::size_t f = 0; f < out.codings.size(); ++f) terms.push_back({{f}, out.codings[f].column});
  for (const auto& inter : options.interactions) {
    Term t;
    for (const auto& col : inter) t.factors.push_back(index_of(col));
    std::sort(t.factors.begin(), t.factors.end());
    if (std::adjacent_find(t.factors.begin(), t.factors.end()) != t.factors.end())
      throw InputError("interactions", "'" + inter.front() + "*...'", "repeats a factor");
    for (std::size_t k = 0; k < t.factors.size(); ++k) t.name += (k ? "*" : "") + out.codings[t.factors[k]].column;
    terms.push_back(t);
  }
  // Aliasing: a term whose column is a combination of the earlier ones is
  // confounded with them in this design; it is left out and reported.
  std::vector<Term> kept;
  for (const auto& t : terms) {
    auto trial = kept;
    trial.push_back(t);
    if (matrix_rank(design(trial, coded)) == static_cast<Eigen::Index>(trial.size()) + 1) kept.push_back(t);
    else out.aliased.push_back(t.name);
  }
  if (static_cast<std::size_t>(y.size()) < kept.size() + 1)
    throw InputError("observations", std::to_string(y.size()), "fewer than the model's terms");
  out.full = fit(kept, coded, y);
  out.best = out.full;
  out.selection = options.select ? options.selection : Selection::none;
  if (out.selection == Selection::none) return out;
  if (out.full.residual_df == 0) {
    out.note = "saturated model (no residual degrees of freedom): term significance undefined, no selection";
    out.selection = Selection::none;
    return out;
  }
  std::size_t n_fixed = 0;  // blocks lead the term list (an aliased block is not among them)
  while (n_fixed < kept.size() && n_fixed < n_blocks && kept[n_fixed].factors.size() == 1 &&
         kept[n_fixed].factors[0] < n_blocks)
    ++n_fixed;
  std::vector<Term> fixed(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(n_fixed));
  std::vector<Term> pool(kept.begin() + static_cast<std::ptrdiff_t>(n_fixed), kept.end());
  auto with = [&](const std::vector<Term>& chosen) {
    auto t = fixed;
    t.insert(t.end(), chosen.begin(), chosen.end());
    return t;
  };
  // p of the term at position j of `terms` (1 + j in the fit); an exact fit
  // determines every term, an undefined p otherwise counts as 1.
  auto p_of = [](const LinearFit& f, std::size_t j) {
    const auto& p = f.terms[j + 1].p_value;
    return p ? *p : (f.sse == 0 ? 0.0 : 1.0);
  };
  std::vector<Term> chosen;
  if (out.selection == Selection::forward) {
    // Start from the blocks; a term is eligible once every lower-order term
    // made of its factors that the candidate list holds is in the model.
    while (true) {
      std::optional<std::size_t> best;
      double best_p = 2;
      for (std::size_t c = 0; c < pool.size(); ++c) {
        bool in = false, eligible = true;
        for (const auto& t : chosen) in = in || t.name == pool[c].name;
        for (const auto& lower : pool)
          if (contains(pool[c], lower)) {
            bool have = false;
            for (const auto& t : chosen) have = have || t.name == lower.name;
            eligible = eligible && have;
          }
        if (in || !eligible) continue;
        auto trial = chosen;
        trial.push_back(pool[c]);
        const auto model = with(trial);
        if (y.size() <= static_cast<Eigen::Index>(model.size()) + 1) continue;  // needs a residual df
        const double p = p_of(fit(model, coded, y), model.size() - 1);
        if (p < best_p) best_p = p, best = c;
      }
      if (!best || best_p >= options.alpha) break;
      chosen.push_back(pool[*best]);
      out.steps.push_back({"added", pool[*best].name, best_p});
    }
  } else {
    // Backward: drop the least significant removable term while its p
    // exceeds alpha; a lower-order term stays while a term holding it stays.
    chosen = pool;
    while (!chosen.empty()) {
      const LinearFit cur = fit(with(chosen), coded, y);
      std::optional<std::size_t> worst;
      double worst_p = -1;
      for (std::size_t j = 0; j < chosen.size(); ++j) {
        bool in_higher = false;
        for (std::size_t k = 0; k < chosen.size(); ++k) in_higher = in_higher || contains(chosen[k], chosen[j]);
        if (in_higher) continue;
        const double pv = p_of(cur, n_fixed + j);
        if (pv > worst_p) worst_p = pv, worst = j;
      }
      if (!worst || worst_p <= options.alpha) break;
      out.steps.push_back({"removed", chosen[*worst].name, cur.terms[n_fixed + *worst + 1].p_value});
      chosen.erase(chosen.begin() + static_cast<std::ptrdiff_t>(*worst));
    }
  }
  // Report the chosen terms in the order they were requested.
  std::vector<Term> ordered;
  for (const auto& t : pool)
    for (const auto& c : chosen)
      if (c.name == t.name) ordered.push_back(t);
  kept = with(ordered);
  out.best = fit(kept, coded, y);
  return out;
}

}  // namespace reckon::stats
