#include "studies/reproduce_report.h"

#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/json_file.h"
#include "common/output_file.h"
#include "stats/figures.h"
#include "stats/reproduce.h"
#include "studies/html_page.h"
#include "studies/reproduce_hq.h"

namespace reckon::studies {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using html::escape;

constexpr const char* kCss =
    "td.v-reproduced{background:#dff3df}td.v-within_rounding{background:#fff3c4}td.v-not_reproduced{background:#fbe0e0}\n"
    "details{margin:0.3em 0}summary{cursor:pointer}td.r{font-size:85%;text-align:left;color:#333}\n";

std::string verdict_words(const std::string& v) {
  return v == "reproduced" ? "reproduced" : v == "within_rounding" ? "within rounding" : "not reproduced";
}

// ours and the difference to two more decimals than the thesis prints.
std::string fixed(const json& v, int decimals) {
  if (!v.is_number()) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v.get<double>());
  return b;
}

std::string rows_table(const json& rows) {
  std::ostringstream h;
  h << "<table><tr><th class=\"l\">table</th><th class=\"l\">what</th><th>published</th><th>ours</th><th>ours &minus; "
       "published</th><th class=\"l\">verdict</th><th class=\"l\">known reason (source)</th></tr>\n";
  for (const auto& r : rows) {
    const std::string pub = r["published_text"].get<std::string>();
    const int d = stats::printed_decimals(pub) + 2;
    const std::string v = r["verdict"].get<std::string>();
    std::string reason;
    if (r["reason"].is_string()) {
      reason = escape(r["reason"].get<std::string>());
      if (r["reason_source"].is_string()) reason += " <i>(" + escape(r["reason_source"].get<std::string>()) + ")</i>";
    } else if (v != "reproduced") {
      reason = "no reason known";
    }
    h << "<tr><td class=\"l\">" << escape(r["table"].get<std::string>()) << "</td><td class=\"l\">"
      << escape(r["item"].get<std::string>()) << "</td><td>" << escape(pub) << "</td><td>" << fixed(r["ours"], d)
      << "</td><td>" << fixed(r["difference"], d) << "</td><td class=\"l v-" << v << "\">" << verdict_words(v)
      << "</td><td class=\"r\">" << reason << "</td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

json rows_of(const json& doc, const std::string& chapter, const std::string& table = "") {
  json out = json::array();
  for (const auto& r : doc["rows"])
    if (r["chapter"] == chapter && (table.empty() || r["table"] == table)) out.push_back(r);
  return out;
}

std::string counts_text(const json& rows) {
  int n[3] = {0, 0, 0};
  for (const auto& r : rows) {
    const std::string v = r["verdict"].get<std::string>();
    ++n[v == "reproduced" ? 0 : v == "within_rounding" ? 1 : 2];
  }
  char b[160];
  std::snprintf(b, sizeof b, "%d reproduced, %d within rounding, %d not reproduced (of %zu)", n[0], n[1], n[2], rows.size());
  return b;
}

// "Bandwidth 31 % of 51 points, Neal-Smith ..., OCM ..." from reproduce hq's summary.
std::string level_agreement(const json& summary) {
  std::string out;
  static const char* const methods[][2] = {{"bandwidth", "Bandwidth"}, {"neal_smith", "Neal-Smith"}, {"ocm", "OCM"}};
  for (const auto& [key, name] : methods) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s %.0f %% of %d points", out.empty() ? "" : ", ", name,
                  100 * summary[key]["level_agreement"].get<double>(), summary[key]["points"].get<int>());
    out += b;
  }
  return out;
}

std::string level_text(const json& v) { return v.is_number() ? std::to_string(v.get<int>()) : "&ndash;"; }

}  // namespace

std::string reproduction_html(const json& doc, const fs::path& plots_dir) {
  html::Figures figure(plots_dir);
  std::ostringstream h;
  h << html::page_head("reckon reproduce all: Thurling (2000) regenerated", kCss);
  h << "<h1>The thesis reproduced: published numbers against reckon's</h1>\n<p>Thurling, <i>Improving UAV Handling "
       "Qualities Using Time Delay Compensation</i> (AFIT 2000). Every number below the thesis prints is regenerated "
       "from the thesis's own inputs (the tables in <code>"
    << escape(doc["data_dir"].get<std::string>()) << "</code>) by the same code the individual commands run, and set "
       "beside the printed value.</p>\n";

  // Summary.
  h << "<div class=\"summary\" id=\"summary\"><h2>Summary</h2>\n<table><tr><th class=\"l\">chapter</th><th>reproduced</th>"
       "<th>within rounding</th><th>not reproduced</th><th>numbers</th></tr>\n";
  int all[4] = {0, 0, 0, 0};
  for (const auto& c : doc["summary"]) {
    h << "<tr><td class=\"l\">" << escape(c["title"].get<std::string>()) << "</td><td>" << c["reproduced"].dump()
      << "</td><td>" << c["within_rounding"].dump() << "</td><td>" << c["not_reproduced"].dump() << "</td><td>"
      << c["total"].dump() << "</td></tr>\n";
    all[0] += c["reproduced"].get<int>(), all[1] += c["within_rounding"].get<int>();
    all[2] += c["not_reproduced"].get<int>(), all[3] += c["total"].get<int>();
  }
  h << "<tr><th class=\"l\">all</th><th>" << all[0] << "</th><th>" << all[1] << "</th><th>" << all[2] << "</th><th>"
    << all[3] << "</th></tr>\n</table>\n<ul>\n";
  for (const auto& c : doc["summary"]) {
    const int tot = c["total"].get<int>(), rep = c["reproduced"].get<int>() + c["within_rounding"].get<int>();
    const std::string ch = c["chapter"].get<std::string>();
    h << "<li><b>" << escape(c["title"].get<std::string>()) << ":</b> " << rep << " of " << tot
      << " reproduced or within rounding. ";
    if (ch == "A") h << "The airframe's literal factors regenerate the tables to the printed digits.";
    if (ch == "3")
      h << "<b>Mostly not reproduced, and not expected to be:</b> these rows set a criterion's predicted rating "
           "against the rating pilots gave in flight (the thesis publishes its own predictions only as figures). The "
           "thesis itself found the criteria pessimistic and imprecise; the Level agreement is the fairer measure: "
           "the flown rating lies in the predicted Level for "
        << level_agreement(doc["hq"]["summary"]) << ".";
    if (ch == "5")
      h << "<b>Not reproduced:</b> the thesis does not give the Section 5.5 pilot, task sequence, turbulence intensity "
           "or noise levels, so the absolute RMS errors differ; the pattern with delay is reproduced (docs/sim.md).";
    if (ch == "F")
      h << "The statistics regenerate from the printed raw data. Those not reproduced are lower confidence bounds "
           "the thesis computed with the wrong t value (data/thesis/README.md) and model intercepts whose reason is "
           "not known (docs/stats.md).";
    h << "</li>\n";
  }
  h << "</ul>\n<p class=\"note\"><b>Verdict rule</b> (one rule for every row, <code>studies/verdict.h</code>): "
    << escape(doc["verdict_rule"].get<std::string>()) << ".</p>\n</div>\n";
  h << "<p>Sections: <a href=\"#tables-a\">Tables A.1-A.2</a> &middot; <a href=\"#chapter-3\">Chapter 3</a> &middot; "
       "<a href=\"#chapter-5\">Tables 5.2-5.5</a> &middot; <a href=\"#appendix-f\">Appendix F</a> &middot; "
       "<a href=\"#run\">run time</a></p>\n";

  // Tables A.1-A.2.
  h << "<h2 id=\"tables-a\">Tables A.1-A.2: short-period literal factors</h2>\n<p>Table A.1: the catalogue's F-8 DFBW "
       "(the stability derivatives of Appendix A.1, <code>f8-dfbw-landing</code> at 337.05 ft/s and Q = 130.65 psf, "
       "<code>f8-dfbw-formation</code> at Q = 277 psf and an assumed 662 ft/s) through eq. A.2-A.14. Table A.2: the "
       "eq. A.15 fit of five derivatives to the Princeton VRA's published omega_sp, zeta_sp and n_z_alpha from the "
       "Navion start of navion.m, with a replica of the MATLAB <code>fmins</code> the thesis used "
       "(<code>airframe/literal_factor_fit.h</code>). "
    << counts_text(rows_of(doc, "A")) << ".</p>\n"
    << rows_table(rows_of(doc, "A"));

  // Chapter 3.
  const json& hq = doc["hq"];
  h << "<h2 id=\"chapter-3\">Chapter 3: the criteria against the flight ratings</h2>\n<p>What <code>reckon reproduce "
       "hq</code> computes: for each configuration and delay flown (Tables 3.1-3.4 for the F-8 DFBW and the VRA, "
       "Table F.5 with the true delays of F.3 for the Utility UAV), the Bandwidth criterion's in-flight CHR (eq. 2.16), "
       "the Neal-Smith Level (original criterion, Table 2.1 bandwidth) and the OCM's HQR (eq. 2.20), against the "
       "average rating flown. No constant is tuned to the flight data. "
    << counts_text(rows_of(doc, "3")) << ".</p>\n";
  h << "<table><tr><th class=\"l\">method</th><th>mean |predicted &minus; flown CHR|</th><th>flown rating in the predicted "
       "Level</th><th>points</th><th class=\"l\">note</th></tr>\n";
  for (const char* m : {"bandwidth", "neal_smith", "ocm"}) {
    const json& s = hq["summary"][m];
    h << "<tr><td class=\"l\">" << m << "</td><td>" << html::number(s["mae_chr"], "%.2f") << "</td><td>"
      << html::number(json(100 * s["level_agreement"].get<double>()), "%.0f %%") << "</td><td>" << s["points"].dump()
      << "</td><td class=\"l\">" << escape(s["note"].get<std::string>()) << "</td></tr>\n";
  }
  h << "</table>\n<h3>The Chapter 3 figures redrawn</h3>\n<p>Each configuration is a trace across its delays over the "
       "category's Level boundaries; each trace has its own marker shape, so coincident points stay visible.</p>\n"
    << figure("bandwidth_cat_A", "Bandwidth criterion, Category A: F-8 formation, VRA tracking, Utility UAV.")
    << figure("bandwidth_cat_C", "Bandwidth criterion, Category C: F-8 and VRA landing.")
    << figure("neal_smith_cat_A", "Neal-Smith chart, Category A ('old' boundaries).")
    << figure("neal_smith_cat_C", "Neal-Smith chart, Category C ('old' boundaries).");
  h << "<h3>Levels</h3>\n<p>The Level of each prediction against the Level of the flown rating (CHR &le; 3.5: 1, &le; 6.5: "
       "2, else 3). Neal-Smith gives a Level only, so it is graded here and not in the rows below.</p>\n"
       "<table><tr><th class=\"l\">configuration</th><th>table</th><th>added ms</th><th>flown CHR</th><th>flown Level</th>"
       "<th>Bandwidth Level</th><th>Neal-Smith Level</th><th>OCM Level</th></tr>\n";
  for (const auto& p : hq["points"]) {
    auto lev = [&p](const char* m) {
      const json& l = p[m]["level"];
      const bool match = p[m]["level_match"].is_boolean() && p[m]["level_match"].get<bool>();
      return std::string("<td class=\"") + (l.is_number() ? (match ? "v-reproduced" : "v-not_reproduced") : "") + "\">" +
             level_text(l) + "</td>";
    };
    h << "<tr><td class=\"l\">" << escape(p["config"].get<std::string>()) << "</td><td>"
      << escape(p["table"].get<std::string>()) << "</td><td>" << html::number(json(p["delay_s"].get<double>() * 1000), "%.0f")
      << "</td><td>" << html::number(p["flown_chr"], "%.4g") << "</td><td>" << level_text(p["flown_level"]) << "</td>"
      << lev("bandwidth") << lev("neal_smith") << lev("ocm") << "</tr>\n";
  }
  h << "</table>\n<h3>Predicted ratings against the flown ones</h3>\n" << rows_table(rows_of(doc, "3"));

  // Chapter 5.
  const json& sim = doc["sim"];
  h << "<h2 id=\"chapter-5\">Tables 5.2-5.5: simulated RMS tracking error</h2>\n<p>What <code>reckon reproduce "
       "sim</code> computes, with its defaults: "
    << sim["runs"].dump() << " Monte Carlo runs per point, seed " << sim["seed"].dump()
    << ", the four predictor variants at 33-200 ms added delay. Units: " << escape(sim["units"].get<std::string>()) << ". "
    << counts_text(rows_of(doc, "5")) << ". Assumptions (the thesis does not state them):</p>\n<ul>\n";
  for (const auto& a : sim["assumptions"]) h << "<li>" << escape(a.get<std::string>()) << "</li>\n";
  h << "</ul>\n" << rows_table(rows_of(doc, "5"));

  // Appendix F.
  const json& st = doc["stats"];
  h << "<h2 id=\"appendix-f\">Appendix F: flight-test statistics and models</h2>\n<p>What <code>reckon reproduce "
       "stats</code> computes: the descriptive Tables F.2, F.4-F.6, F.8, F.11-F.14 and F.16-F.19 from the raw tables "
       "(N, mean, min, max, std, the 90 % CI), and the response-surface models F.3-F.10 refitted on the printed "
       "terms. "
    << counts_text(rows_of(doc, "F")) << ". Open a table for its rows.</p>\n";
  h << "<table><tr><th class=\"l\">table</th><th class=\"l\">title</th><th class=\"l\">counts</th></tr>\n";
  std::vector<std::string> tables;
  for (const auto& t : st["descriptive"]) tables.push_back(t["table"].get<std::string>());
  for (const auto& m : st["models"]) tables.push_back("eq. " + m["equation"].get<std::string>());
  std::map<std::string, std::string> titles;
  for (const auto& t : st["descriptive"]) titles[t["table"].get<std::string>()] = t["title"].get<std::string>();
  for (const auto& m : st["models"])
    titles["eq. " + m["equation"].get<std::string>()] = "published: " + m["published_model"].get<std::string>() +
                                                       "; ours: " + m["ours"].get<std::string>();
  for (const auto& t : tables)
    h << "<tr><td class=\"l\">" << escape(t) << "</td><td class=\"l\">" << escape(titles[t]) << "</td><td class=\"l\">"
      << counts_text(rows_of(doc, "F", t)) << "</td></tr>\n";
  h << "</table>\n";
  for (const auto& t : tables)
    h << "<details><summary>" << escape(t) << ": " << counts_text(rows_of(doc, "F", t)) << "</summary>\n"
      << rows_table(rows_of(doc, "F", t)) << "</details>\n";
  h << "<h3>Figures 5.1-5.8 redrawn from the raw tables</h3>\n";
  for (int k = 1; k <= 8; ++k)
    h << figure("figure_5_" + std::to_string(k), "Figure 5." + std::to_string(k) + " of the thesis, from the raw tables.");

  // Run time and commands.
  h << "<h2 id=\"run\">Run time and the individual commands</h2>\n<table><tr><th class=\"l\">part</th><th>wall time "
       "(s)</th></tr>\n";
  for (auto it = doc["timing_s"].begin(); it != doc["timing_s"].end(); ++it)
    h << "<tr><td class=\"l\">" << escape(it.key()) << "</td><td>" << html::number(it.value(), "%.2f") << "</td></tr>\n";
  h << "</table>\n<p>Every number is in <code>reproduce.json</code> (<code>rows</code>, each with a JSON pointer to "
       "its source; the documents of the individual commands under <code>hq</code>, <code>sim</code>, "
       "<code>stats</code>). The same numbers come from <code>reckon reproduce hq --json</code>, <code>reckon "
       "reproduce sim --json</code> and <code>reckon reproduce stats --json</code>; Tables A.1-A.2 from "
       "<code>airframe_test --gtest_filter='*TableA*'</code> (docs/airframe.md).</p>\n"
       "<p class=\"note\">Written by <code>reckon reproduce all</code>; docs/guide.md explains it.</p>\n</body>\n</html>\n";
  return h.str();
}

ReproductionFiles write_reproduction(const fs::path& dir, const ReproduceAll& r) {
  const json doc = reproduce_all_json(r);
  const std::string non_finite = first_non_finite(doc);
  if (!non_finite.empty()) throw NumericalError("reproduce." + non_finite + " is not a finite number");
  const fs::path plots = dir / "plots";
  make_output_folder("--out", plots.string());
  ReproductionFiles files;
  files.json = dir / "reproduce.json";
  write_output_file("--out", files.json.string(), doc.dump(1, ' ', false, json::error_handler_t::replace) + "\n");
  // The two sets of figures (different files) drawn side by side.
  auto chapter3 = std::async(std::launch::async, [&] { return write_hq_reproduction_charts(r.hq_result, plots.string()); });
  std::vector<stats::FigureFile> figures;
  try {
    figures = stats::write_thesis_figures(r.data_dir, plots);
  } catch (...) {
    chapter3.wait();
    throw;
  }
  for (const auto& f : chapter3.get()) files.plots.emplace_back(f);
  for (const auto& f : figures)
    for (const auto& p : f.files)
      if (p.extension() == ".svg" || p.extension() == ".png") files.plots.push_back(p);
  files.report = dir / "report.html";
  write_output_file("--out", files.report.string(), reproduction_html(doc, plots));
  return files;
}

}  // namespace reckon::studies
