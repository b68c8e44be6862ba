// reckon stats describe|ttest|chi2|rsm: the Appendix F analysis on any rating
// table (CSV, or a table of an SQLite file), or on the passes of a station
// session database (--db: its pass_summary, studies/session_table.h).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "stats/chi_square.h"
#include "stats/descriptive.h"
#include "stats/groups.h"
#include "stats/rsm.h"
#include "stats/selection.h"
#include "stats/table.h"
#include "stats/welch.h"
#include "studies/session_table.h"
#include "studies/stats_json.h"

namespace reckon::cli {

using nlohmann::json;
namespace st = reckon::stats;
using studies::fit_json;
using studies::key_json;

namespace {

struct Input {
  std::string data, table = "ratings", db, value, exclude, fill;
  bool json = false;
  // --db: the passes each file's pass_summary left out (filled by load()).
  mutable std::vector<studies::ExcludedPasses> excluded;
  mutable std::vector<std::size_t> unrated;  // complete passes analysed without a rating
};

void add_input(CLI::App* c, Input& in, bool value = true) {
  auto* data = c->add_option("--data", in.data, "CSV file, or an SQLite file (with --table)");
  auto* table = c->add_option("--table", in.table, "table of the SQLite --data file to read")->capture_default_str();
  auto* db = c->add_option("--db", in.db,
                           "a station session database: its rated, complete passes (columns as Table F.3: "
                           "tau_d_ms, tau_d_true_ms, rp, group, task, chr, pior, rmste_deg, ...)");
  db->excludes(data)->excludes(table);
  if (value) c->add_option("--value", in.value, "column to analyse (e.g. chr, pior, rmste_deg)")->required();
  c->add_option("--exclude", in.exclude, "leave out rows where COLUMN=VALUE[,VALUE...] (e.g. status=session_not_flown)");
  if (value)
    c->add_option("--fill", in.fill,
                  "count an empty --value cell as this number (Table F.8: an X after PIOR 5 counts as 5)");
  c->add_flag("--json", in.json, "print one JSON document");
}

// The file the rows come from: --data, or --db.
const std::string& source(const Input& in) {
  if (in.data.empty() && in.db.empty())
    throw InputError("data", "''", "give --data FILE (a CSV or SQLite table) or --db SESSION (a station session database)");
  return in.db.empty() ? in.data : in.db;
}

// Reads --data or --db (or another file of the same kind) and applies
// --exclude and --fill.
st::Table load(const Input& in, const std::string& path) {
  st::Table t;
  if (!in.db.empty()) {
    studies::SessionPasses s = studies::read_session_passes(path);
    in.excluded.push_back(s.excluded);
    in.unrated.push_back(s.unrated);
    t = std::move(s.table);
  } else {
    t = st::read_table(path, in.table);
  }
  if (!in.exclude.empty()) t = st::without_rows(std::move(t), in.exclude);
  if (!in.fill.empty()) st::fill_empty_cells(t, in.value, parse_number("fill", in.fill));
  return t;
}

st::TConvention parse_t_values(const std::string& s) {
  if (s == "printed-table" || s == "printed") return st::TConvention::printed_table;
  if (s == "exact") return st::TConvention::exact;
  throw InputError("t-values", "'" + s + "'", "expected printed-table (the thesis) or exact");
}

std::string fmt4(const std::optional<double>& v) {
  if (!v) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", *v);
  return b;
}

std::string key_text(const st::Sample& s) {
  std::string k;
  for (const auto& c : s.key_order) k += (k.empty() ? "" : " ") + c + "=" + s.key.at(c);
  return k;
}

// ---- describe ---------------------------------------------------------------

struct DescribeArgs {
  Input in;
  std::string by, groups, t_values = "printed-table";
  double confidence = 0.90;
};

// With --db: where the rows came from and what was left out, for the JSON
// document; prints the same as a line in the text output.
void add_source(json& doc, const Input& in, const std::string& second = "") {
  if (in.db.empty()) return;
  doc["db"] = in.db;
  doc["table"] = "pass_summary (complete passes; unrated ones with empty rating cells)";
  if (!in.excluded.empty()) doc["excluded_passes"] = studies::excluded_json(in.excluded.front());
  if (!in.unrated.empty()) doc["unrated_passes"] = in.unrated.front();
  if (!second.empty() && in.excluded.size() > 1) doc["excluded_passes_data2"] = studies::excluded_json(in.excluded[1]);
}

void print_excluded(const Input& in) {
  for (std::size_t i = 0; i < in.excluded.size(); ++i) {
    const auto& e = in.excluded[i];
    std::printf("%s passes left out: %zu voided, %zu incomplete, %zu open; %zu unrated pass(es) in, without ratings\n",
                i == 0 ? in.db.c_str() : "--data2", e.voided, e.incomplete, e.open, in.unrated[i]);
  }
}

void run_describe(const DescribeArgs& a) {
  const st::Table t = load(a.in, source(a.in));
  const st::CiOptions ci{a.confidence, parse_t_values(a.t_values)};
  const auto samples = st::split_samples(t, a.in.value, st::split_list(a.by), st::parse_grouping(a.groups));
  json rows = json::array();
  for (const auto& s : samples) {
    const st::Descriptive d = st::describe(s.values, ci);
    json r{{"group", s.group}, {"key", key_json(s)},     {"n", d.n},          {"mean", opt(d.mean)},
           {"min", opt(d.min)}, {"max", opt(d.max)},     {"std", opt(d.std)}, {"lower_ci", opt(d.lower_ci)},
           {"upper_ci", opt(d.upper_ci)}, {"t", opt(d.t)}, {"missing", s.missing}};
    if (!d.undefined.empty()) r["undefined"] = d.undefined;
    rows.push_back(r);
  }
  if (a.in.json) {
    json doc{{"data", a.in.data}, {"value", a.in.value}, {"confidence", a.confidence},
             {"t_values", a.t_values == "exact" ? "exact" : "printed-table"},
             {"ci", "mean +/- t(1 - alpha/2, N - 1) * STD / sqrt(N)"}, {"rows", rows}};
    if (!a.in.db.empty()) doc.erase("data");
    add_source(doc, a.in);
    print_json(doc);
    return;
  }
  std::printf("%-8s %-22s %3s %10s %8s %8s %9s %10s %10s\n", "GROUP", "KEY", "N", "MEAN", "MIN", "MAX", "STD",
              "LOWER CI", "UPPER CI");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const st::Descriptive d = st::describe(samples[i].values, ci);
    std::printf("%-8s %-22s %3zu %10s %8s %8s %9s %10s %10s%s\n", samples[i].group.c_str(), key_text(samples[i]).c_str(),
                d.n, fmt4(d.mean).c_str(), fmt4(d.min).c_str(), fmt4(d.max).c_str(), fmt4(d.std).c_str(),
                fmt4(d.lower_ci).c_str(), fmt4(d.upper_ci).c_str(), d.undefined.empty() ? "" : ("  (" + d.undefined + ")").c_str());
  }
  print_excluded(a.in);
}

// ---- two-sample selection shared by ttest and chi2 ---------------------------

struct CompareArgs {
  Input in;
  std::string data2, compare, by, method = "two-sample";
  double alpha = 0.10;
};

void add_compare(CLI::App* c, CompareArgs& a, bool by_required) {
  add_input(c, a.in);
  c->add_option("--data2", a.data2,
                "second file: compare its rows (B) with those of --data or --db (A); with --db, another session database");
  c->add_option("--compare", a.compare,
                "A against B within --data: 'rp' (Pilot = RP 1-3 against FTE = RP 4-6) or COLUMN=A,B");
  auto* by = c->add_option("--by", a.by, "compare at each level of these columns (e.g. tau_d_ms)");
  if (by_required) by->required();
  c->add_option("--alpha", a.alpha, "two-sided significance level (thesis: 0.10, 90 % confidence)")->capture_default_str();
}

st::Comparison select_samples(const CompareArgs& a) {
  const st::Table t = load(a.in, source(a.in));
  const auto by = st::split_list(a.by);
  if (a.data2.empty()) return st::compare_within(t, a.in.value, by, a.compare, a.by);
  if (!a.compare.empty()) throw InputError("compare", a.compare, "use either --data2 or --compare, not both");
  const st::Table t2 = load(a.in, a.data2);
  return st::pair_levels(st::split_samples(t, a.in.value, by, st::Grouping::none),
                         st::split_samples(t2, a.in.value, by, st::Grouping::none), by, source(a.in), a.data2, a.by);
}

json summary_json(const st::SampleSummary& s, std::size_t missing) {
  return {{"n", s.n}, {"mean", opt(s.mean)}, {"std", opt(s.std)}, {"missing", missing}};
}

void run_ttest(const CompareArgs& a) {
  const st::Comparison c = select_samples(a);
  json rows = json::array();
  std::vector<st::WelchResult> results;
  for (const auto& p : c.levels) {
    const st::WelchResult w = st::welch_t_test(p.a.values, p.b.values, a.alpha);
    results.push_back(w);
    json r{{"key", key_json(p.a)}, {"a", summary_json(w.a, p.a.missing)}, {"b", summary_json(w.b, p.b.missing)},
           {"mean_difference", opt(w.mean_difference)}, {"t", opt(w.t)}, {"df", opt(w.df)},
           {"p_value", opt(w.p_value)}, {"t_critical", opt(w.t_critical)}, {"significant", opt(w.significant)}};
    if (!w.note.empty()) r["note"] = w.note;
    rows.push_back(r);
  }
  if (a.in.json) {
    json doc{{"test", "Welch t-test (unknown, unequal variances), two-sided"}, {"value", a.in.value},
             {"a", c.label_a}, {"b", c.label_b}, {"alpha", a.alpha}, {"rows", rows}};
    add_source(doc, a.in, a.data2);
    print_json(doc);
    return;
  }
  std::printf("Welch t-test of %s: A = %s, B = %s, alpha = %g (two-sided)\n", a.in.value.c_str(), c.label_a.c_str(),
              c.label_b.c_str(), a.alpha);
  std::printf("%-22s %3s %9s %3s %9s %9s %8s %8s  %s\n", "KEY", "NA", "MEAN A", "NB", "MEAN B", "t", "df", "p",
              "different?");
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& w = results[i];
    std::printf("%-22s %3zu %9s %3zu %9s %9s %8s %8s  %s%s\n", key_text(c.levels[i].a).c_str(), w.a.n,
                fmt4(w.a.mean).c_str(), w.b.n, fmt4(w.b.mean).c_str(), fmt4(w.t).c_str(), fmt4(w.df).c_str(),
                fmt4(w.p_value).c_str(), w.significant ? (*w.significant ? "yes" : "no") : "undefined",
                w.note.empty() ? "" : ("  (" + w.note + ")").c_str());
  }
  print_excluded(a.in);
}

void run_chi2(const CompareArgs& a) {
  const st::Comparison c = select_samples(a);
  std::vector<st::ChiSquareLevel> levels;
  for (const auto& p : c.levels) levels.push_back({key_text(p.a), p.a.values, p.b.values});
  const st::ChiSquareMethod method = st::parse_chi_square_method(a.method);
  const st::ChiSquareResult r = st::chi_square_compare(levels, method, a.alpha);
  json per = json::array();
  for (std::size_t i = 0; i < c.levels.size(); ++i) {
    double sa = 0, sb = 0;
    for (double v : c.levels[i].a.values) sa += v;
    for (double v : c.levels[i].b.values) sb += v;
    per.push_back({{"key", key_json(c.levels[i].a)}, {"n_a", c.levels[i].a.values.size()},
                   {"n_b", c.levels[i].b.values.size()}, {"total_a", sa}, {"total_b", sb},
                   {"contribution", i < r.contributions.size() ? opt(r.contributions[i]) : json(nullptr)}});
  }
  json doc{{"test", std::string("chi-square, ") + st::to_string(method)}, {"method", st::to_string(method)},
           {"value", a.in.value}, {"a", c.label_a}, {"b", c.label_b}, {"levels", r.levels}, {"alpha", a.alpha},
           {"statistic", opt(r.statistic)}, {"df", opt(r.df)}, {"p_value", opt(r.p_value)},
           {"critical", opt(r.critical)}, {"significant", opt(r.significant)}, {"per_level", per}};
  if (!r.note.empty()) doc["note"] = r.note;
  add_source(doc, a.in, a.data2);
  if (a.in.json) {
    print_json(doc);
    return;
  }
  std::printf("chi-square (%s) of %s: A = %s, B = %s over T = %zu levels\n", st::to_string(method), a.in.value.c_str(),
              c.label_a.c_str(), c.label_b.c_str(), r.levels);
  std::printf("chi2 = %s, df = %s, p = %s, critical (alpha %g) = %s: %s\n", fmt4(r.statistic).c_str(),
              fmt4(r.df).c_str(), fmt4(r.p_value).c_str(), a.alpha, fmt4(r.critical).c_str(),
              r.significant ? (*r.significant ? "significant difference" : "no significant difference") : "undefined");
  if (!r.note.empty()) std::printf("note: %s\n", r.note.c_str());
  print_excluded(a.in);
}

// ---- rsm ----------------------------------------------------------------------

struct RsmArgs {
  Input in;
  std::string response, factors, interactions, blocks, select = "forward";
  double alpha = 0.10;
};

void run_rsm(const RsmArgs& a) {
  const st::Table t = load(a.in, source(a.in));
  st::RsmOptions o;
  for (const auto& f : st::split_list(a.factors)) o.factors.push_back(st::parse_factor(f));
  for (const auto& f : st::split_list(a.blocks)) o.blocks.push_back(st::parse_factor(f));
  if (o.factors.empty()) throw InputError("factors", "''", "at least one factor is needed");
  o.interactions = st::parse_interactions(a.interactions);
  o.alpha = a.alpha;
  o.selection = st::parse_selection(a.select);
  const st::RsmResult r = st::fit_response_surface(t, a.response, o);
  json codings = json::array();
  for (const auto& c : r.codings) {
    json j{{"factor", c.column}, {"type", c.numeric ? "numeric" : "levels"}};
    if (c.numeric) j["centre"] = c.centre, j["half_range"] = c.half_range, j["coded"] = "(x - centre) / half_range";
    else j["levels"] = c.levels, j["coded"] = "levels spaced evenly from -1 to +1 in this order";
    codings.push_back(j);
  }
  json steps = json::array();
  for (const auto& s : r.steps) steps.push_back({{"action", s.action}, {"term", s.term}, {"p_value", opt(s.p_value)}});
  json doc{{"response", a.response}, {"alpha", a.alpha},     {"selection", st::to_string(r.selection)},
           {"codings", codings},     {"blocks", r.blocks},   {"aliased", r.aliased},
           {"steps", steps},         {"full", fit_json(r.full, a.alpha)}, {"best", fit_json(r.best, a.alpha)}};
  if (!r.note.empty()) doc["note"] = r.note;
  add_source(doc, a.in);
  if (a.in.json) {
    print_json(doc);
    return;
  }
  std::printf("response surface for %s (coded factors, %s selection at alpha %g)\n", a.response.c_str(),
              st::to_string(r.selection), a.alpha);
  for (const auto& al : r.aliased) std::printf("aliased (left out): %s\n", al.c_str());
  for (const auto& s : r.steps) std::printf("%s %s (p = %s)\n", s.action.c_str(), s.term.c_str(), fmt4(s.p_value).c_str());
  std::printf("best model: %s =", a.response.c_str());
  for (std::size_t j = 0; j < r.best.terms.size(); ++j) {
    const auto& term = r.best.terms[j];
    if (j == 0) std::printf(" %.4f", term.coefficient);
    else std::printf(" %s %.4f %s", term.coefficient < 0 ? "-" : "+", std::fabs(term.coefficient), term.name.c_str());
  }
  std::printf("\n%-30s %10s %10s %8s %8s\n", "TERM", "COEF", "SE", "t", "p");
  for (const auto& term : r.best.terms)
    std::printf("%-30s %10.4f %10s %8s %8s\n", term.name.c_str(), term.coefficient, fmt4(term.std_error).c_str(),
                fmt4(term.t).c_str(), fmt4(term.p_value).c_str());
  if (!r.note.empty()) std::printf("note: %s\n", r.note.c_str());
  print_excluded(a.in);
}

}  // namespace

void register_reproduce_stats_commands(CLI::App& app);  // cmd_reproduce_stats.cc

void register_stats_commands(CLI::App& app) {
  register_reproduce_stats_commands(app);
  auto* stats = app.add_subcommand("stats", "rating statistics: describe, ttest, chi2, rsm (thesis Appendix F)");
  stats->require_subcommand(1);

  auto da = std::make_shared<DescribeArgs>();
  auto* d = stats->add_subcommand("describe", "N, mean, min, max, std and the 90 % CI on the mean, per group");
  add_input(d, da->in);
  d->add_option("--by", da->by, "group by these columns, comma separated (e.g. tau_d_ms or session,tau_d_ms)");
  d->add_option("--groups", da->groups,
                "'rp': rows RP (all), FTE (RP 4-6) and Pilot (RP 1-3), from column rp; 'role': the same rows from "
                "column group (Pilot or FTE: a session database's recorded roles)");
  d->add_option("--confidence", da->confidence, "two-sided confidence level")->capture_default_str();
  d->add_option("--t-values", da->t_values, "printed-table (t to three decimals, as the thesis) or exact")
      ->capture_default_str();
  d->callback([da] { run_describe(*da); });

  auto ta = std::make_shared<CompareArgs>();
  auto* t = stats->add_subcommand("ttest", "Welch t-test of two groups at each level");
  add_compare(t, *ta, false);
  t->callback([ta] { run_ttest(*ta); });

  auto ca = std::make_shared<CompareArgs>();
  auto* c = stats->add_subcommand("chi2", "overall chi-square comparison of two groups across the levels of --by");
  add_compare(c, *ca, true);
  c->add_option("--method", ca->method, "two-sample (the thesis's conclusions), homogeneity or welch-sum")
      ->capture_default_str();
  c->callback([ca] { run_chi2(*ca); });

  auto ra = std::make_shared<RsmArgs>();
  auto* r = stats->add_subcommand("rsm", "response-surface regression on coded factors with best-model selection");
  add_input(r, ra->in, false);
  r->add_option("--response", ra->response, "response column")->required();
  r->add_option("--factors", ra->factors, "factors, comma separated; a text factor may fix its level order: task:1A/2A/2B")
      ->required();
  r->add_option("--interactions", ra->interactions, "interactions, comma separated: a*b,a*b*c");
  r->add_option("--blocks", ra->blocks, "block factors kept in every model (e.g. group:Pilot/FTE)");
  r->add_option("--select", ra->select, "forward, backward or none")->capture_default_str();
  r->add_option("--alpha", ra->alpha, "significance level for term selection")->capture_default_str();
  r->callback([ra] { run_rsm(*ra); });
}

}  // namespace reckon::cli
