#include "studies/reproduce_all.h"

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <cmath>
#include <map>

#include "airframe/catalogue.h"
#include "airframe/literal_factor_fit.h"
#include "airframe/units.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "common/number.h"
#include "common/progress.h"
#include "stats/csv.h"
#include "stats/reproduce.h"
#include "studies/json.h"
#include "studies/reproduce_hq.h"
#include "studies/reproduce_sim.h"
#include "studies/sim_json.h"
#include "studies/stats_json.h"

namespace reckon::studies {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Where the documentation states why a number differs (cited in the report).
constexpr const char* kAirframeDoc = "docs/airframe.md, Reproduction of Tables A.1 and A.2";
constexpr const char* kHqDoc = "docs/hq.md, Reproduction (reckon reproduce hq)";
constexpr const char* kSimDoc = "docs/sim.md, Reproduction: reckon reproduce sim";
constexpr const char* kStatsDoc = "docs/stats.md, Reproduction results (reckon reproduce stats)";
constexpr const char* kDataReadme = "data/thesis/README.md, Known issues";
constexpr const char* kNoReason = "no reason known";

std::optional<double> number_at(const json& doc, const std::string& pointer) {
  const json& v = doc.at(json::json_pointer(pointer));
  if (!v.is_number()) return std::nullopt;
  return v.get<double>();
}

// A row graded by the rule; the pointers resolve in `doc` (the whole document).
ReproductionRow make_row(const json& doc, std::string chapter, std::string table, std::string item,
                         const std::string& published_text, const std::string& published_pointer,
                         const std::string& ours_pointer, bool documented_rounding_issue = false) {
  ReproductionRow r;
  r.chapter = std::move(chapter);
  r.table = std::move(table);
  r.item = std::move(item);
  r.published_text = published_text;
  r.published = parse_number("published", published_text);
  r.published_pointer = published_pointer;
  r.ours_pointer = ours_pointer;
  r.ours = number_at(doc, ours_pointer);
  if (r.ours) r.difference = *r.ours - r.published;
  r.verdict = printed_verdict(r.ours, published_text, documented_rounding_issue);
  return r;
}

void set_reason(ReproductionRow& r, const std::string& reason, const std::string& source) {
  r.reason = reason;
  r.source = source;
}

// --- Tables A.1 and A.2 ----------------------------------------------------------------------

const char* const kLiteralColumns[] = {"omega_sp_rad_s", "zeta_sp", "t_theta2_s", "k_theta"};

json literal_factors_json(const airframe::LiteralFactors& lf) {
  return json{{"omega_sp_rad_s", lf.omega_sp_rad_s}, {"zeta_sp", lf.zeta_sp}, {"t_theta2_s", lf.T_theta2_s},
              {"k_theta", lf.K_theta}};
}

std::map<std::string, double> parameters(const stats::Table& t) {
  std::map<std::string, double> p;
  const std::size_t name = t.column("name"), value = t.column("value");
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (const auto v = t.number(i, value)) p[t.text(i, name)] = *v;
  return p;
}

double required(const stats::Table& t, std::size_t row, const std::string& column) {
  const auto v = t.number(row, t.column(column));
  if (!v) throw InputError(t.source + ": " + column, "(empty)", "needs a number in row " + std::to_string(row + 1));
  return *v;
}

// Table A.1: the catalogue's F-8 DFBW (stability derivatives of A.1) through
// eq. A.2-A.14. Table A.2: the eq. A.15 fit from the Navion start with the
// thesis's own optimiser (MATLAB fmins), against the LOES of Table A.2.
json tables_a_json(const fs::path& dir, const stats::Table& a1, const stats::Table& a2) {
  json out{{"a1", json::array()}, {"a2", json::array()}};
  const char* f8[] = {"f8-dfbw-landing", "f8-dfbw-formation"};
  for (std::size_t i = 0; i < a1.rows.size() && i < 2; ++i) {
    json row = literal_factors_json(airframe::load_catalogue_aircraft(f8[i]).literal_factors());
    row["aircraft"] = f8[i];
    row["flight_condition"] = a1.text(i, a1.column("flight_condition"));
    out["a1"].push_back(row);
  }
  const auto navion = parameters(stats::read_csv((dir / "a2_navion_parameters.csv").string()));
  const stats::Table vra = stats::read_csv((dir / "a2_vra_literal_factors.csv").string());
  airframe::FitOptions fmins;
  fmins.method = airframe::FitMethod::matlab_fmins;
  for (std::size_t i = 0; i < a2.rows.size(); ++i) {
    const double kias = required(a2, i, "airspeed_kias"), altitude_ft = required(a2, i, "altitude_ft");
    std::optional<std::size_t> k;
    for (std::size_t j = 0; j < vra.rows.size(); ++j)
      if (required(vra, j, "airspeed_kias") == kias) k = j;
    if (!k) throw InputError("a2_vra_literal_factors.csv", format_number(kias), "has no row for this airspeed");
    const airframe::PublishedShortPeriod in{required(vra, *k, "m_de_per_s2"), required(vra, *k, "omega_sp_rad_s"),
                                            required(vra, *k, "zeta_sp"), required(vra, *k, "nz_alpha_g_rad")};
    const bool high = altitude_ft > 0;
    const double u0 = airframe::navion_true_airspeed_m_s(kias, high ? navion.at("tas_factor_15000ft") : 1.0);
    const double rho = (high ? navion.at("rho_15000ft") : navion.at("rho_sea_level")) * airframe::units::kg_m3_per_slug_ft3;
    const airframe::FitResult fit = airframe::fit_literal_factors(in, u0, airframe::navion_start(u0, rho), fmins);
    json row = literal_factors_json(fit.literal_factors);
    row["airspeed_kias"] = kias;
    row["altitude_ft"] = altitude_ft;
    row["method"] = "matlab_fmins";
    row["cost_J"] = fit.cost;
    row["evaluations"] = fit.evaluations;
    row["t_theta2_target_s"] = fit.target.T_theta2_s;
    out["a2"].push_back(row);
  }
  return out;
}

void tables_a_rows(const json& doc, const stats::Table& a1, const stats::Table& a2, std::vector<ReproductionRow>& rows) {
  const char* labels[] = {"omega_sp (rad/s)", "zeta_sp", "T_theta2 (s)", "K_theta"};
  for (std::size_t i = 0; i < doc["tables_a"]["a1"].size(); ++i)
    for (int c = 0; c < 4; ++c) {
      const std::string col = kLiteralColumns[c];
      rows.push_back(make_row(doc, "A", "A.1", doc["tables_a"]["a1"][i]["aircraft"].get<std::string>() + " " + labels[c],
                              a1.text(i, a1.column(col)), "", "/tables_a/a1/" + std::to_string(i) + "/" + col));
    }
  for (std::size_t i = 0; i < doc["tables_a"]["a2"].size(); ++i) {
    const json& r = doc["tables_a"]["a2"][i];
    for (int c = 0; c < 4; ++c) {
      const std::string col = kLiteralColumns[c];
      char item[96];
      std::snprintf(item, sizeof item, "VRA %.0f KIAS, %.0f ft %s", r["airspeed_kias"].get<double>(),
                    r["altitude_ft"].get<double>(), labels[c]);
      // 86 KIAS T_theta2: eq. A.12 itself gives 0.61038 from the printed inputs (a rounding issue of the table).
      const bool known = col == "t_theta2_s" && r["airspeed_kias"].get<double>() == 86;
      ReproductionRow row = make_row(doc, "A", "A.2", item, a2.text(i, a2.column(col)), "",
                                     "/tables_a/a2/" + std::to_string(i) + "/" + col, known);
      if (known)
        set_reason(row, "the eq. A.12 target from the printed inputs, (86 x 6080/3600 / 32.2) / 7.39 = 0.61038 s, rounds "
                        "to 0.6104; the thesis prints 0.6103 (its fmins run stopped short of the target)", kAirframeDoc);
      rows.push_back(row);
    }
  }
}

// --- Chapter 3 -------------------------------------------------------------------------------

void chapter3_rows(const json& doc, const hq::HqReproduction& hqr, std::vector<ReproductionRow>& rows) {
  for (std::size_t i = 0; i < hqr.points.size(); ++i) {
    const hq::ReproductionPoint& p = hqr.points[i];
    const std::string at = "/hq/points/" + std::to_string(i);
    char where[160];
    std::snprintf(where, sizeof where, "%s, +%.0f ms: ", p.config.id.c_str(), p.delay_s * 1000);
    ReproductionRow bw = make_row(doc, "3", p.config.table, std::string(where) + "Bandwidth CHR (eq. 2.16) vs flown",
                                  p.flown_chr_text, at + "/flown_chr", at + "/bandwidth/chr_inflight");
    if (!bw.ours)
      set_reason(bw, p.bandwidth.omega_180_rad_s
                         ? std::string(kNoReason) + " (no in-flight CHR although omega_180 exists)"
                         : "no prediction: the loop has no delay and its phase never reaches -180 deg, so there is no "
                           "omega_180, no tau_p and no CHR (the VRA at zero added delay)",
                 kHqDoc);
    else if (bw.verdict != Verdict::reproduced)
      set_reason(bw, "a criterion's prediction against a flight rating, not a regenerated thesis number; method-level "
                     "reading: the eq. 2.16 regression is too flat (+0.57 CHR per 100 ms), close at small delay and "
                     "under-predicting at large delay, and the Bandwidth Levels are pessimistic, as the thesis reports",
                 kHqDoc);
    rows.push_back(bw);
    ReproductionRow oc = make_row(doc, "3", p.config.table, std::string(where) + "OCM HQR (eq. 2.20) vs flown",
                                  p.flown_chr_text, at + "/flown_chr", at + "/ocm/hqr");
    if (!oc.ours)
      set_reason(oc, "no prediction: " + p.ocm_error.value_or("the OCM could not be solved"), kHqDoc);
    else if (oc.verdict != Verdict::reproduced)
      set_reason(oc, "a criterion's prediction against a flight rating; method-level reading: the OCM's HQR hardly moves "
                     "with delay (the crossover regression the thesis found, Section 3.1.1), so it under-predicts the "
                     "degraded points by 2-6 CHR; the OCM constants tau and omega_w are not given by the thesis",
                 kHqDoc);
    rows.push_back(oc);
  }
}

// --- Chapter 5 -------------------------------------------------------------------------------

void chapter5_rows(const json& doc, const sim::Reproduction& r, std::vector<ReproductionRow>& rows) {
  for (std::size_t v = 0; v < r.variants.size(); ++v)
    for (std::size_t k = 0; k < r.variants[v].points.size(); ++k) {
      const sim::ReproPoint& p = r.variants[v].points[k];
      const std::string at = "/sim/variants/" + std::to_string(v) + "/points/" + std::to_string(k);
      char where[160];
      std::snprintf(where, sizeof where, "%s, +%.0f ms: ", r.variants[v].name.c_str(), p.additional_delay_ms);
      for (const bool comp : {false, true}) {
        const std::string& text = comp ? p.published_compensated_text : p.published_uncompensated_text;
        if (text.empty()) continue;
        const std::string which = comp ? "compensated" : "uncompensated";
        ReproductionRow row = make_row(doc, "5", r.variants[v].table, std::string(where) + "RMS error " + which,
                                       text, at + "/published_" + which, at + "/rms_" + which);
        if (row.verdict != Verdict::reproduced)
          set_reason(row, "absolute levels not reproduced: the thesis does not give its Section 5.5 pilot, the task "
                          "sequence, sigma_w or the noise levels; ours are stated assumptions (the pattern - "
                          "uncompensated error growing with delay, the theta-using predictors flat - is reproduced)",
                     kSimDoc);
        rows.push_back(row);
      }
    }
}

// --- Appendix F ------------------------------------------------------------------------------

bool rms_table(const std::string& id) {
  return id == "F.6" || id == "F.13" || id == "F.14" || id == "F.18" || id == "F.19";
}

void appendix_f_rows(const json& doc, const stats::StatsReproduction& r, std::vector<ReproductionRow>& rows) {
  for (std::size_t t = 0; t < r.tables.size(); ++t) {
    const auto& tab = r.tables[t];
    for (std::size_t i = 0; i < tab.values.size(); ++i) {
      const stats::ValueComparison& v = tab.values[i];
      const std::string at = "/stats/descriptive/" + std::to_string(t) + "/values/" + std::to_string(i);
      const std::string item = v.group + (v.key.empty() ? "" : " " + v.key + " ms") + " " + v.statistic;
      ReproductionRow row = make_row(doc, "F", tab.spec.id, item, v.published_text, at + "/published", at + "/ours");
      if (row.verdict == Verdict::within_rounding && rms_table(tab.spec.id))
        set_reason(row, "the raw RMSTE/RMSDE the statistic is computed from are printed with only four decimals",
                   std::string(kStatsDoc) + "; data/thesis/README.md, Verification");
      else if (row.verdict == Verdict::not_reproduced && v.agreement == stats::Agreement::not_reproducible)
        set_reason(row, "the published raw data cannot give the printed value: " +
                            (v.reason.empty() ? std::string("see the source") : v.reason),
                   std::string(kDataReadme) + " (Published statistics that cannot be reproduced); " + kStatsDoc);
      else if (row.verdict != Verdict::reproduced)
        set_reason(row, v.reason.empty() ? kNoReason : v.reason, v.reason.empty() ? "" : "reckon reproduce stats");
      rows.push_back(row);
    }
  }
  for (std::size_t m = 0; m < r.models.size(); ++m) {
    const auto& mod = r.models[m];
    for (std::size_t i = 0; i < mod.terms.size(); ++i) {
      const stats::TermComparison& term = mod.terms[i];
      const std::string at = "/stats/models/" + std::to_string(m) + "/terms/" + std::to_string(i);
      char printed[64];
      std::snprintf(printed, sizeof printed, "%.*f", term.decimals, term.published);
      ReproductionRow row = make_row(doc, "F", "eq. " + mod.spec.id, mod.spec.response + " model, " + term.name,
                                     printed, at + "/published", at + "/ours");
      if (row.verdict != Verdict::reproduced)
        set_reason(row, term.name == "intercept"
                            ? "no reason known: the slope reproduces, but no model of the eight candidate terms (all "
                              "256 subsets tried) gives the printed intercept"
                            : (term.reason.empty() ? kNoReason : term.reason),
                   term.name == "intercept" ? kStatsDoc : "");
      rows.push_back(row);
    }
  }
}

std::vector<ChapterCounts> count(const std::vector<ReproductionRow>& rows) {
  std::vector<ChapterCounts> out{{"A", "Tables A.1-A.2: literal factors"},
                                 {"3", "Chapter 3: criteria against the flight ratings (Tables 3.1-3.4, F.5)"},
                                 {"5", "Chapter 5: simulated RMS error (Tables 5.2-5.5)"},
                                 {"F", "Appendix F: statistics and models"}};
  for (const auto& r : rows)
    for (auto& c : out)
      if (c.chapter == r.chapter) {
        if (r.verdict == Verdict::reproduced) ++c.reproduced;
        else if (r.verdict == Verdict::within_rounding) ++c.within_rounding;
        else ++c.not_reproduced;
      }
  return out;
}

}  // namespace

ReproduceAll reproduce_all(const ReproduceAllOptions& o) {
  ReproduceAll out;
  out.data_dir = o.data_dir.empty() ? reckon::data_dir() / "thesis" : o.data_dir;
  const fs::path& dir = out.data_dir;
  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar("parts", o.quiet);
  constexpr int parts = 4;
  std::atomic<int> done{0};
  std::mutex timing_mutex;
  // Each part's own wall time; the bar counts the parts finished.
  auto timed = [&](const char* what, auto&& work) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    {
      std::lock_guard<std::mutex> lock(timing_mutex);
      out.timing_s.emplace_back(what, s);
    }
    bar.update(++done, parts);
  };
  bar.update(0, parts);
  // Chapter 3 (one thread) beside the rest; the results do not depend on it.
  auto chapter3 = std::async(std::launch::async, [&] {
    timed("chapter_3", [&] {
      out.hq_result = hq::reproduce_hq(dir);
      out.hq = hq_reproduction_json(out.hq_result);
    });
  });
  stats::Table a1, a2;
  stats::StatsReproduction stats_result;
  sim::Reproduction sim_result;
  try {
    timed("tables_a", [&] {
      a1 = stats::read_csv((dir / "a1_f8_short_period.csv").string());
      a2 = stats::read_csv((dir / "a2_vra_loes.csv").string());
      out.tables_a = tables_a_json(dir, a1, a2);
    });
    timed("appendix_f", [&] {
      stats_result = stats::reproduce_stats(dir);
      out.stats = stats_reproduction_json(stats_result, dir, {});
    });
    timed("chapter_5", [&] {
      sim::ReproduceOptions so;  // reproduce sim's defaults: 20 runs, seed 1, the extra rows
      so.threads = std::max(1, o.threads);
      sim_result = reproduce_sim(so, "crossover", dir);
      out.sim = reproduction_json(sim_result, "", {});
      out.sim_runs = sim_result.runs;
    });
  } catch (...) {
    chapter3.wait();  // never leave the task running on destroyed state
    throw;
  }
  chapter3.get();
  out.timing_s.emplace_back("total", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

  const json doc{{"tables_a", out.tables_a}, {"hq", out.hq}, {"sim", out.sim}, {"stats", out.stats}};
  tables_a_rows(doc, a1, a2, out.rows);
  chapter3_rows(doc, out.hq_result, out.rows);
  chapter5_rows(doc, sim_result, out.rows);
  appendix_f_rows(doc, stats_result, out.rows);
  // A tie the thesis rounded the other way: say so rather than guess a cause.
  for (auto& row : out.rows)
    if (row.verdict == Verdict::within_rounding && row.ours && printed_tie(*row.ours, row.published_text))
      set_reason(row, "a tie: ours lies exactly half a unit of the last printed digit from the printed value; the rule "
                      "rounds it away from zero, the thesis rounded it the other way",
                 "the verdict rule, studies/verdict.h");
  out.summary = count(out.rows);
  return out;
}

json reproduce_all_json(const ReproduceAll& r) {
  json rows = json::array();
  for (const auto& row : r.rows)
    rows.push_back(json{{"chapter", row.chapter},
                        {"table", row.table},
                        {"item", row.item},
                        {"published_text", row.published_text},
                        {"published", row.published},
                        {"ours", opt(row.ours)},
                        {"difference", opt(row.difference)},
                        {"verdict", to_string(row.verdict)},
                        {"reason", row.reason.empty() ? json(nullptr) : json(row.reason)},
                        {"reason_source", row.source.empty() ? json(nullptr) : json(row.source)},
                        {"ours_pointer", row.ours_pointer},
                        {"published_pointer", row.published_pointer.empty() ? json(nullptr) : json(row.published_pointer)}});
  json summary = json::array();
  for (const auto& c : r.summary)
    summary.push_back(json{{"chapter", c.chapter},
                           {"title", c.title},
                           {"reproduced", c.reproduced},
                           {"within_rounding", c.within_rounding},
                           {"not_reproduced", c.not_reproduced},
                           {"total", c.total()}});
  json timing = json::object();
  for (const auto& [what, s] : r.timing_s) timing[what] = s;
  return json{{"study", "reckon reproduce all: the thesis's published numbers regenerated"},
              {"data_dir", r.data_dir.string()},
              {"verdict_rule", verdict_rule_text()},
              {"sim_runs", r.sim_runs},
              {"summary", summary},
              {"rows", rows},
              {"timing_s", timing},
              {"tables_a", r.tables_a},
              {"hq", r.hq},
              {"sim", r.sim},
              {"stats", r.stats}};
}

}  // namespace reckon::studies
