#include "studies/study_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "common/json_file.h"
#include "common/output_file.h"
#include "hq/charts.h"
#include "hq/neal_smith_levels.h"
#include "plot/chart.h"
#include "studies/figures.h"
#include "studies/html_page.h"

namespace reckon::studies {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using fig::colour;
using fig::column;
using fig::num;
using fig::panel;
using fig::series;

std::vector<double> delays_ms(const json& doc) {
  std::vector<double> out;
  for (const auto& d : doc["delays_s"]) out.push_back(d.get<double>() * 1000);
  return out;
}

std::string esc(const std::string& s) { return html::escape(s); }

std::string fmt(const json& v, const char* f) { return html::number(v, f); }

std::string level_text(const json& v) { return v.is_number() ? std::to_string(v.get<int>()) : "&ndash;"; }

std::string crossing_cell(const json& c) {
  const std::string s = c["status"].get<std::string>();
  char b[160];
  if (s == "found") {
    std::snprintf(b, sizeof b, "<b>%.1f ms</b><br><small>%.0f&ndash;%.0f ms grid, %s</small>", c["delay_ms"].get<double>(),
                  c["grid_s"][0].get<double>() * 1000, c["grid_s"][1].get<double>() * 1000,
                  c["method"].get<std::string>().c_str());
    return b;
  }
  if (s == "at_zero") return "at 0 ms";
  if (s == "beyond_grid") {
    std::snprintf(b, sizeof b, "&gt; %.0f ms", c["grid_s"][1].get<double>() * 1000);
    return b;
  }
  return "undefined";
}

}  // namespace

std::vector<fs::path> write_study_plots(const fs::path& dir, const json& doc) {
  std::vector<fs::path> files;
  auto keep = [&files](const plot::FigureFiles& f) {
    files.push_back(f.svg);
    files.push_back(f.png);
  };
  const std::vector<double> dms = delays_ms(doc);
  const json& loops = doc["loops"];
  const std::string model = doc["model"].get<std::string>();

  // Ratings against delay: each criterion's Level and the OCM's HQR.
  {
    plot::Figure f;
    f.title = model + ": ratings against added delay";
    f.height_px = 800;
    plot::Panel bw = panel("added delay (ms)", "Bandwidth Level"), ns = panel("added delay (ms)", "Neal-Smith Level"),
                hqr = panel("added delay (ms)", "OCM HQR (eq. 2.20)");
    bw.y_min = ns.y_min = 0.5;
    bw.y_max = ns.y_max = 3.5;
    hqr.rules = {plot::Rule{3.5, "Level 1/2"}, plot::Rule{6.5, "Level 2/3"}};
    for (std::size_t i = 0; i < loops.size(); ++i) {
      const std::string lab = loops[i]["label"].get<std::string>();
      std::vector<double> bl;
      for (const auto& p : loops[i]["bandwidth"])
        bl.push_back(p["level"].is_number() ? num(p["level"]) : num(p["level_at_zero_tau_p"]));
      bw.series.push_back(series(lab, dms, bl, {}, "linespoints", "", colour(i)));
      ns.series.push_back(series(lab, dms, column(loops[i]["neal_smith"], "level"), {}, "linespoints", "", colour(i)));
      hqr.series.push_back(series(lab, dms, column(loops[i]["ocm"], "hqr"), {}, "linespoints", "", colour(i)));
    }
    f.panels = {bw, ns, hqr};
    keep(plot::write_figure(dir, "ratings_vs_delay", f));
  }
  // The Bandwidth and Neal-Smith charts, each loop a trace across delay.
  {
    std::vector<hq::ChartTrace> bw, ns;
    for (const auto& l : loops) {
      hq::ChartTrace b{l["label"].get<std::string>(), {}, {}, {}}, n = b;
      for (const auto& p : l["bandwidth"])
        if (p["omega_bw_rad_s"].is_number() && p["tau_p_s"].is_number()) {
          b.x.push_back(num(p["omega_bw_rad_s"]));
          b.y.push_back(num(p["tau_p_s"]));
          b.delay_s.push_back(num(p["delay_s"]));
        }
      for (const auto& p : l["neal_smith"])
        if (p["compensation_deg"].is_number() && p["resonance_db"].is_number()) {
          n.x.push_back(num(p["compensation_deg"]));
          n.y.push_back(num(p["resonance_db"]));
          n.delay_s.push_back(num(p["delay_s"]));
        }
      // A loop without any defined point has no trace (gnuplot has nothing to draw).
      if (!b.x.empty()) bw.push_back(b);
      if (!n.x.empty()) ns.push_back(n);
    }
    for (const auto& p : hq::write_bandwidth_chart(dir, "bandwidth_chart", model + ", added delay " +
                                                       std::to_string(static_cast<int>(dms.front())) + "-" +
                                                       std::to_string(static_cast<int>(std::lround(dms.back()))) + " ms",
                                                   hq::parse_category(doc["category"].get<std::string>()), bw))
      files.push_back(p);
    for (const auto& p : hq::write_neal_smith_chart(dir, "neal_smith_chart", model, hq::neal_smith_boundaries_old(), ns))
      files.push_back(p);
  }
  // Bode (exact delay) and Nichols of what the pilot sees at the largest delay.
  {
    char t[160];
    std::snprintf(t, sizeof t, "%s: pilot's view theta/stick at +%.0f ms (exact delay)", model.c_str(),
                  num(loops[0]["bode"]["additional_delay_s"]) * 1000);
    std::vector<std::pair<std::string, json>> bodes;
    for (const auto& l : loops) bodes.emplace_back(l["label"].get<std::string>(), l["bode"]);
    for (const auto& p : write_bode_and_nichols(dir, t, bodes)) files.push_back(p);
  }
  if (doc["simulation"].contains("skipped")) return files;
  // Simulated RMSTE and RMSDE with their 90 % confidence intervals.
  {
    std::vector<std::pair<std::string, json>> pts;
    for (const auto& l : loops) pts.emplace_back(l["label"].get<std::string>(), l["monte_carlo"]["points"]);
    for (const auto& p : write_rms_figure(dir, "rms_errors", model + ": simulated tracking (crossover pilot, 90% CI)", pts))
      files.push_back(p);
  }
  // One pass of each loop: theta_T, theta_D, theta_pred and the stick.
  for (const auto& l : loops) {
    char t[200];
    std::snprintf(t, sizeof t, "%s %s: one pass at +%.0f ms", model.c_str(), l["title"].get<std::string>().c_str(),
                  num(l["time_history"]["additional_delay_s"]) * 1000);
    for (const auto& p : write_time_history_figure(dir, "time_history_" + l["label"].get<std::string>(), t, l["time_history"]))
      files.push_back(p);
  }
  return files;
}

std::string study_html(const json& doc, const fs::path& plots_dir) {
  html::Figures figure(plots_dir);
  const json& loops = doc["loops"];
  const json& as = doc["assumptions"];
  const std::string model = doc["model"].get<std::string>();
  std::ostringstream h;
  h << html::page_head("reckon study: " + model);
  char line[400];
  std::snprintf(line, sizeof line, "%s, baseline delay %.0f ms, added delays %.0f&ndash;%.0f ms (%zu points), Category %s",
                esc(model).c_str(), doc["model_delay_s"].get<double>() * 1000, doc["delays_s"].front().get<double>() * 1000,
                doc["delays_s"].back().get<double>() * 1000, doc["delays_s"].size(), doc["category"].get<std::string>().c_str());
  h << "<h1>How much delay can " << esc(model) << " stand?</h1>\n<p>" << line << ".</p>\n";
  h << "<div class=\"summary\" id=\"summary\"><h2>Summary</h2>\n<ul>\n";
  for (const auto& s : doc["summary"]) h << "<li>" << esc(s.get<std::string>()) << "</li>\n";
  h << "</ul>\n<p class=\"note\">Level 1 is satisfactory, Level 2 acceptable with tolerable workload, Level 3 controllable "
       "only. The thesis found Neal-Smith the most accurate of the three criteria against flight ratings and all of them "
       "pessimistic for the UAV (Sections 3.1.1, 3.1.4).";
  if (doc["runs"].get<int>() < 20)
    h << " The simulation used " << doc["runs"].get<int>()
      << " runs per point (fewer than the thesis's 20, to keep the default study short; <code>--runs 20</code> or more "
         "narrows the confidence intervals).";
  if (!doc["complete"].get<bool>()) h << " <b>This is one shard of a sharded study: its Monte Carlo table is partial.</b>";
  h << "</p></div>\n";

  // Contents and loops.
  h << "<h2 id=\"loops\">What was studied</h2>\n<table><tr><th class=\"l\">loop</th><th class=\"l\">compensator (canonical spec)</th></tr>\n";
  for (const auto& l : loops)
    h << "<tr><td class=\"l\">" << esc(l["title"].get<std::string>()) << "</td><td class=\"l\"><code>"
      << (l["compensator"].is_string() ? esc(l["compensator"].get<std::string>()) : "none") << "</code></td></tr>\n";
  h << "</table>\n<p class=\"note\">Every compensator compensates the added delay (<code>delay=auto</code>); the "
       "aircraft's own " << fmt(doc["model_delay_s"], "%.3f") << " s is always in the loop.</p>\n";

  // Crossings.
  h << "<h2 id=\"crossings\">Where each criterion changes Level</h2>\n<p>"
    << esc(as["crossings"].get<std::string>()) << ", to better than 1 ms.</p>\n"
    << "<table><tr><th class=\"l\">loop</th><th>Bandwidth &rarr; L2</th><th>Bandwidth &rarr; L3</th><th>Neal-Smith &rarr; L2</th>"
       "<th>Neal-Smith &rarr; L3</th><th>OCM &rarr; L2</th><th>OCM &rarr; L3</th></tr>\n";
  for (const auto& l : loops) {
    h << "<tr><td class=\"l\">" << esc(l["label"].get<std::string>()) << "</td>";
    for (const std::string crit : {"bandwidth", "neal_smith", "ocm"})
      for (int lev : {2, 3})
        for (const auto& c : l["crossings"])
          if (c["criterion"] == crit && c["level"] == lev) h << "<td>" << crossing_cell(c) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n" << figure("ratings_vs_delay", "Each criterion's rating against added delay, every loop.");

  // Bandwidth.
  h << "<h2 id=\"bandwidth\">Bandwidth criterion</h2>\n<p>" << esc(as["bandwidth"].get<std::string>()) << ".</p>\n"
    << figure("bandwidth_chart", "omega_BW against tau_p with the Level boundaries; each loop a trace across the added delays.");
  for (const auto& l : loops) {
    h << "<h3>" << esc(l["title"].get<std::string>()) << "</h3>\n<table><tr><th>added ms</th><th>omega_180</th><th>omega_BW</th>"
         "<th>limited by</th><th>tau_p (s)</th><th>Level</th><th>CHR eq. 2.16</th></tr>\n";
    for (const auto& p : l["bandwidth"])
      h << "<tr><td>" << fmt(json(p["delay_s"].get<double>() * 1000), "%.1f")
        << "</td><td>" << fmt(p["omega_180_rad_s"], "%.4f") << "</td><td>" << fmt(p["omega_bw_rad_s"], "%.4f") << "</td><td>"
        << (p["limited_by"].is_string() ? esc(p["limited_by"].get<std::string>()) : "&ndash;") << "</td><td>"
        << fmt(p["tau_p_s"], "%.4f") << "</td><td>"
        << (p["level"].is_number() ? level_text(p["level"])
                                   : (p["level_at_zero_tau_p"].is_number() ? level_text(p["level_at_zero_tau_p"]) + "*" : "&ndash;"))
        << "</td><td>" << fmt(p["chr_inflight"], "%.2f") << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<p class=\"note\">* Level at tau_p = 0: the phase never reaches -180 deg, so tau_p is undefined (docs/hq.md).</p>\n";

  // Neal-Smith.
  h << "<h2 id=\"neal-smith\">Neal-Smith criterion</h2>\n<p>" << esc(as["neal_smith"].get<std::string>())
    << ". Where no stable pilot meets the droop rule the criterion has no solution and its cells are empty.</p>\n"
    << figure("neal_smith_chart", "Pilot compensation against closed-loop resonance with the Level regions ('old' boundaries).");
  for (const auto& l : loops) {
    h << "<h3>" << esc(l["title"].get<std::string>()) << "</h3>\n<table><tr><th>added ms</th><th>K_p</th><th>lead (s)</th>"
         "<th>lag (s)</th><th>compensation (deg)</th><th>resonance (dB)</th><th>droop (dB)</th><th>Level</th></tr>\n";
    for (const auto& p : l["neal_smith"])
      h << "<tr><td>" << fmt(json(p["delay_s"].get<double>() * 1000), "%.1f") << "</td><td>" << fmt(p["pilot_gain"], "%.4g")
        << "</td><td>" << fmt(p["lead_s"], "%.4f") << "</td><td>" << fmt(p["lag_s"], "%.4f") << "</td><td>"
        << fmt(p["compensation_deg"], "%.2f") << "</td><td>" << fmt(p["resonance_db"], "%.2f") << "</td><td>"
        << fmt(p["droop_db"], "%.2f") << "</td><td>" << level_text(p["level"]) << "</td></tr>\n";
    h << "</table>\n";
  }

  // OCM.
  h << "<h2 id=\"ocm\">Optimal Control Model pilot</h2>\n<p>" << esc(as["ocm"].get<std::string>())
    << ". Parameters: " << esc(as["ocm_parameters"].dump())
    << ". The thesis found its HQR regression unusable once delay was added (Section 3.1.1): read its trend, not its "
       "number.</p>\n";
  for (const auto& l : loops) {
    h << "<h3>" << esc(l["title"].get<std::string>()) << "</h3>\n<table><tr><th>added ms</th><th>cost J</th><th>RMS error</th>"
         "<th>crossover (rad/s)</th><th>phase margin (deg)</th><th>HQR</th><th>Level</th></tr>\n";
    for (const auto& p : l["ocm"])
      h << "<tr><td>" << fmt(json(p["delay_s"].get<double>() * 1000), "%.1f") << "</td><td>" << fmt(p["cost_J"], "%.4f")
        << "</td><td>" << fmt(p["rms_error"], "%.4f") << "</td><td>" << fmt(p["crossover_rad_s"], "%.4f") << "</td><td>"
        << fmt(p["phase_margin_deg"], "%.1f") << "</td><td>" << fmt(p["hqr"], "%.2f") << "</td><td>" << level_text(p["level"])
        << "</td></tr>\n";
    h << "</table>\n";
  }

  // Frequency response.
  h << "<h2 id=\"frequency\">What the pilot sees: frequency response</h2>\n<p>theta per unit stick as the pilot sees it "
       "(the compensator's pilot view) at the largest added delay, with the delay exact (no Pade).</p>\n"
    << figure("bode", "Bode diagram with the exact delay.") << figure("nichols", "Nichols chart.");

  // Simulation.
  h << "<h2 id=\"simulation\">Simulated tracking</h2>\n";
  if (doc["simulation"].contains("skipped")) {
    h << "<p>Not simulated: " << esc(doc["simulation"]["skipped"].get<std::string>()) << ".</p>\n";
  } else {
    h << "<p>" << esc(as["simulation"].get<std::string>()) << ". " << doc["runs"].get<int>()
      << " Monte Carlo runs per point, seed " << doc["seed"].dump()
      << "; RMSTE is the RMS tracking error, RMSDE the RMS of the error the pilot sees; &plusmn; is the 90% confidence "
         "half-width (t distribution).</p>\n"
      << figure("rms_errors", "RMSTE and RMSDE against added delay with 90% confidence intervals.");
    h << "<table><tr><th class=\"l\">loop</th><th>added ms</th><th>RMSTE (deg)</th><th>&plusmn;</th><th>RMSDE (deg)</th>"
         "<th>&plusmn;</th><th>desired %</th><th>PIO runs</th></tr>\n";
    for (const auto& l : loops)
      for (const auto& p : l["monte_carlo"]["points"])
        h << "<tr><td class=\"l\">" << esc(l["label"].get<std::string>()) << "</td><td>" << fmt(p["additional_delay_ms"], "%.1f")
          << "</td><td>" << fmt(p["rmste_deg"]["mean"], "%.4f") << "</td><td>" << fmt(p["rmste_deg"]["ci90"], "%.4f")
          << "</td><td>" << fmt(p["rmsde_deg"]["mean"], "%.4f") << "</td><td>" << fmt(p["rmsde_deg"]["ci90"], "%.4f")
          << "</td><td>" << fmt(p["pct_desired"], "%.1f") << "</td><td>" << p["pio_runs"].dump() << "</td></tr>\n";
    h << "</table>\n<h3>Time histories</h3>\n<p>The first run of each loop at the largest added delay: the task "
         "theta_T, the delayed pitch theta_D, what the display shows (theta_pred; equal to theta_D uncompensated) and the "
         "stick.</p>\n";
    for (const auto& l : loops)
      h << figure("time_history_" + l["label"].get<std::string>(), "One pass " + l["title"].get<std::string>() + ".");
  }

  // Robustness.
  h << "<h2 id=\"robustness\">Robustness of the state predictor</h2>\n";
  const json& r = doc["robustness"];
  if (r.contains("skipped")) {
    h << "<p>Not studied: " << esc(r["skipped"].get<std::string>()) << ".</p>\n";
  } else {
    h << "<p>" << esc(as["robustness"].get<std::string>()) << " (thesis Section 3.3.3, Tables D.4, D.5). Added delay "
      << fmt(json(r["delay_s"].get<double>() * 1000), "%.0f") << " ms; literal factors &plusmn;"
      << fmt(json(r["fractions"]["literal"].get<double>() * 100), "%.0f") << "%, derivatives &plusmn;"
      << fmt(json(r["fractions"]["derivative"].get<double>() * 100), "%.0f") << "%, delay &plusmn;"
      << fmt(json(r["fractions"]["delay"].get<double>() * 100), "%.0f") << "%.</p>\n";
    h << "<table><tr><th class=\"l\">case</th><th>omega_BW</th><th>tau_p</th><th>Bandwidth Level</th><th>resonance (dB)</th>"
         "<th>compensation (deg)</th><th>Neal-Smith Level</th></tr>\n";
    auto row = [&h](const std::string& name, const json& k) {
      h << "<tr><td class=\"l\">" << esc(name) << "</td><td>" << fmt(k["bandwidth"]["omega_bw_rad_s"], "%.3f") << "</td><td>"
        << fmt(k["bandwidth"]["tau_p_s"], "%.4f") << "</td><td>" << level_text(k["bandwidth"]["level"]) << "</td><td>"
        << fmt(k["neal_smith"]["resonance_db"], "%.2f") << "</td><td>" << fmt(k["neal_smith"]["compensation_deg"], "%.1f")
        << "</td><td>" << level_text(k["neal_smith"]["level"]) << "</td></tr>\n";
    };
    row("no added delay", r["delay_free"]);
    row("uncompensated", r["uncompensated"]);
    row("nominal predictor", r["nominal"]);
    for (const auto& k : r["perturbations"]) row(k["label"].get<std::string>(), k);
    h << "</table>\n<table><tr><th class=\"l\">group</th><th>cases</th><th>Bandwidth Level changes</th>"
         "<th>Neal-Smith Level changes</th></tr>\n";
    for (auto it = r["spread"].begin(); it != r["spread"].end(); ++it)
      h << "<tr><td class=\"l\">" << esc(it.key()) << "</td><td>" << it.value()["cases"].dump() << "</td><td>"
        << it.value()["level_changes"]["bandwidth"].dump() << "</td><td>" << it.value()["level_changes"]["neal_smith"].dump()
        << "</td></tr>\n";
    h << "</table>\n";
  }

  // How to reproduce.
  const std::string cat = doc["category"].get<std::string>();
  h << "<h2 id=\"reproduce\">Reproducing a number</h2>\n<p>Every number here is in <code>study.json</code>. The individual "
       "commands give the same numbers on the same inputs:</p>\n<ul>\n"
    << "<li><code>reckon hq bandwidth --aircraft " << esc(model) << " --category " << cat
    << " --delays START:STOP:STEP --compensator SPEC --json</code> (likewise <code>hq neal-smith --category " << cat
    << "</code>, <code>hq ocm</code>)</li>\n";
  if (!doc["simulation"].contains("skipped"))
    h << "<li><code>reckon sweep experiments/LOOP.toml --delays START:STOP:STEP --runs " << doc["runs"].get<int>()
      << " --json</code></li>\n";
  if (!r.contains("skipped"))
    h << "<li><code>reckon design sensitivity --aircraft " << esc(model) << " --category " << cat << " --delay "
      << fmt(r["delay_s"], "%.6g") << " --json</code></li>\n";
  h << "</ul>\n<p class=\"note\">Written by <code>reckon study</code>; docs/guide.md explains each section.</p>\n</body>\n</html>\n";
  return h.str();
}

StudyFiles write_study(const fs::path& dir, const json& doc) {
  // study.json first: a NaN in it is a failure to report, not a null to print.
  const std::string non_finite = first_non_finite(doc);
  if (!non_finite.empty()) throw NumericalError("study." + non_finite + " is not a finite number");
  make_output_folder("--out", (dir / "plots").string());
  StudyFiles files;
  files.json = dir / "study.json";
  write_output_file("--out", files.json.string(), doc.dump(1, ' ', false, json::error_handler_t::replace) + "\n");
  if (!doc["simulation"].contains("skipped")) {
    make_output_folder("--out", (dir / "experiments").string());
    for (const auto& l : doc["loops"]) {
      const fs::path p = dir / l["monte_carlo"]["experiment_file"].get<std::string>();
      write_output_file("--out", p.string(), l["monte_carlo"]["experiment_toml"].get<std::string>());
      files.experiments.push_back(p);
    }
  }
  files.plots = write_study_plots(dir / "plots", doc);
  files.report = dir / "report.html";
  write_output_file("--out", files.report.string(), study_html(doc, dir / "plots"));
  return files;
}

}  // namespace reckon::studies
