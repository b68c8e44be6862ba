#include "studies/figures.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "hq/category.h"
#include "hq/charts.h"
#include "hq/neal_smith_levels.h"

namespace reckon::studies {

using nlohmann::json;
namespace fs = std::filesystem;

namespace fig {

double num(const json& v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

std::vector<double> as_vector(const json& a, double scale) {
  std::vector<double> out;
  for (const auto& v : a) out.push_back(num(v) * scale);
  return out;
}

std::vector<double> column(const json& points, const std::string& key) {
  std::vector<double> out;
  for (const auto& p : points) out.push_back(p.contains(key) ? num(p[key]) : std::numeric_limits<double>::quiet_NaN());
  return out;
}

std::string colour(std::size_t i) { return plot::series_colour(i); }

plot::Panel panel(const std::string& xlabel, const std::string& ylabel, bool log_x) {
  plot::Panel p;
  p.xlabel = xlabel;
  p.ylabel = ylabel;
  p.log_x = log_x;
  return p;
}

plot::Series series(const std::string& label, std::vector<double> x, std::vector<double> y, std::vector<double> y_error,
                    const std::string& style, const std::string& dash, const std::string& colour, double width) {
  plot::Series s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  s.y_error = std::move(y_error);
  s.style = style;
  s.dash = dash;
  s.color = colour;
  s.width = width;
  return s;
}

}  // namespace fig

using namespace fig;

namespace {
void keep(Files& files, const plot::FigureFiles& f) {
  files.push_back(f.svg);
  files.push_back(f.png);
}
}  // namespace

Files write_bode_and_nichols(const fs::path& dir, const std::string& title,
                             const std::vector<std::pair<std::string, json>>& bodes) {
  plot::Figure bode;
  bode.title = title;
  bode.height_px = 750;
  plot::Panel mag = panel("omega (rad/s)", "magnitude (dB)", true), ph = panel("omega (rad/s)", "phase (deg)", true);
  ph.rules = {plot::Rule{-180, "-180 deg"}};
  ph.y_min = -720;  // the delay's phase runs away above the criteria's frequencies
  ph.y_max = 90;
  plot::Figure nichols;
  nichols.title = title;
  plot::Panel nc = panel("phase (deg)", "magnitude (dB)");
  nc.x_min = -540;
  nc.x_max = 0;
  nc.y_min = -40;
  nc.y_max = 30;
  for (std::size_t i = 0; i < bodes.size(); ++i) {
    const json& b = bodes[i].second;
    const std::string& lab = bodes[i].first;
    mag.series.push_back(series(lab, as_vector(b["w_rad_s"]), as_vector(b["mag_db"]), {}, "lines", "", colour(i)));
    ph.series.push_back(series(lab, as_vector(b["w_rad_s"]), as_vector(b["phase_deg"]), {}, "lines", "", colour(i)));
    nc.series.push_back(series(lab, as_vector(b["phase_deg"]), as_vector(b["mag_db"]), {}, "lines", "", colour(i)));
  }
  bode.panels = {mag, ph};
  nichols.panels = {nc};
  Files files;
  keep(files, plot::write_figure(dir, "bode", bode));
  keep(files, plot::write_figure(dir, "nichols", nichols));
  return files;
}

Files write_rms_figure(const fs::path& dir, const std::string& stem, const std::string& title,
                       const std::vector<std::pair<std::string, json>>& points) {
  plot::Figure f;
  f.title = title;
  f.height_px = 700;
  plot::Panel te = panel("added delay (ms)", "RMSTE (deg)"), de = panel("added delay (ms)", "RMSDE (deg)");
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<double> x, m1, c1, m2, c2;
    for (const auto& p : points[i].second) {
      x.push_back(num(p["additional_delay_ms"]));
      m1.push_back(num(p["rmste_deg"]["mean"]));
      c1.push_back(num(p["rmste_deg"]["ci90"]));
      m2.push_back(num(p["rmsde_deg"]["mean"]));
      c2.push_back(num(p["rmsde_deg"]["ci90"]));
    }
    te.series.push_back(series(points[i].first, x, m1, c1, "linespoints", "", colour(i)));
    de.series.push_back(series(points[i].first, x, m2, c2, "linespoints", "", colour(i)));
  }
  f.panels = {te, de};
  Files files;
  keep(files, plot::write_figure(dir, stem, f));
  return files;
}

Files write_time_history_figure(const fs::path& dir, const std::string& stem, const std::string& title, const json& h) {
  plot::Figure f;
  f.title = title;
  f.height_px = 650;
  plot::Panel a = panel("t (s)", "pitch (deg)"), b = panel("t (s)", "stick");
  const std::vector<double> ts = as_vector(h["t_s"]);
  a.series = {series("theta_T (task)", ts, as_vector(h["theta_T_deg"]), {}, "lines", "", "#000000", 1.5),
              series("theta_D (delayed)", ts, as_vector(h["theta_D_deg"]), {}, "lines", "", "#1f77b4", 1.5),
              series("theta_{pred} (shown)", ts, as_vector(h["theta_pred_deg"]), {}, "lines", "2", "#d62728", 1.5)};
  b.series = {series("stick", ts, as_vector(h["stick"]), {}, "lines", "", "#2ca02c", 1.5)};
  f.panels = {a, b};
  Files files;
  keep(files, plot::write_figure(dir, stem, f));
  return files;
}

json time_history_json(const sim::TimeHistory& h, double delay_s) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const std::size_t n = h.t.size();
  std::size_t stride = 1;
  if (n > 1 && h.t.back() > 0)
    stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(static_cast<double>(n) / (h.t.back() * 30.0))));
  json t = json::array(), tt = json::array(), td = json::array(), tp = json::array(), st = json::array();
  for (std::size_t i = 0; i < n; i += stride) {
    t.push_back(h.t[i]);
    tt.push_back(h.theta_T[i] * kDeg);
    td.push_back(h.theta_D[i] * kDeg);
    tp.push_back(h.theta_shown[i] * kDeg);
    st.push_back(h.stick[i]);
  }
  return {{"additional_delay_s", delay_s}, {"t_s", t}, {"theta_T_deg", tt}, {"theta_D_deg", td},
          {"theta_pred_deg", tp}, {"stick", st}};
}

Files write_hq_plots(const fs::path& dir, const HqLoop& loop, const json& doc) {
  Files files;
  const json& pts = doc["points"];
  const std::string crit = doc["criterion"].get<std::string>();
  const std::string name = loop.name + (loop.compensator.empty() ? "" : ", " + loop.compensator);
  // Bode and Nichols at each delay asked for.
  std::vector<double> w;
  for (int k = 0; k <= 240; ++k) w.push_back(0.1 * std::pow(10.0, 3.0 * k / 240.0));
  std::vector<std::pair<std::string, json>> bodes;
  for (const auto& p : pts) {
    const double d = p["delay_s"].get<double>();
    const lti::Bode b = loop.at(d).bode(w);
    char lab[48];
    std::snprintf(lab, sizeof lab, "+%.0f ms", d * 1000);
    bodes.emplace_back(lab, json{{"w_rad_s", b.w_rad_s}, {"mag_db", b.mag_db}, {"phase_deg", b.phase_deg}});
  }
  for (const auto& f : write_bode_and_nichols(dir, name + ": theta/stick with the exact delay", bodes)) files.push_back(f);
  // The criterion's chart: one trace across the delays.
  hq::ChartTrace trace{name, {}, {}, {}};
  for (const auto& p : pts) {
    const char* xk = crit == "bandwidth" ? "omega_bw_rad_s" : "compensation_deg";
    const char* yk = crit == "bandwidth" ? "tau_p_s" : "resonance_db";
    if (crit == "ocm" || !p[xk].is_number() || !p[yk].is_number()) continue;
    trace.x.push_back(p[xk].get<double>());
    trace.y.push_back(p[yk].get<double>());
    trace.delay_s.push_back(p["delay_s"].get<double>());
  }
  std::vector<hq::ChartTrace> traces;
  if (!trace.x.empty()) traces.push_back(trace);
  if (crit == "bandwidth")
    for (const auto& f : hq::write_bandwidth_chart(dir, "bandwidth_chart", loop.name,
                                                   hq::parse_category(doc["category"].get<std::string>()), traces))
      files.push_back(f);
  if (crit == "neal-smith") {
    const bool milstd = doc["variant"] == "milstd";
    for (const auto& f : hq::write_neal_smith_chart(dir, "neal_smith_chart", loop.name,
                                                    milstd ? hq::neal_smith_boundaries_new() : hq::neal_smith_boundaries_old(),
                                                    traces))
      files.push_back(f);
  }
  // The rating against delay.
  std::vector<double> dms = column(pts, "delay_s");
  for (double& d : dms) d *= 1000;
  plot::Figure f;
  f.title = name + ": rating against added delay";
  plot::Panel p = panel("added delay (ms)", crit == "ocm" ? "HQR (eq. 2.20)" : "Level");
  if (crit == "ocm") {
    p.rules = {plot::Rule{3.5, "Level 1/2"}, plot::Rule{6.5, "Level 2/3"}};
    p.series.push_back(series("HQR", dms, column(pts, "hqr"), {}, "linespoints", "", colour(0)));
  } else {
    p.y_min = 0.5;
    p.y_max = 3.5;
    std::vector<double> lv = column(pts, "level");
    if (crit == "bandwidth") {
      const std::vector<double> z = column(pts, "level_at_zero_tau_p");
      for (std::size_t i = 0; i < lv.size(); ++i)
        if (std::isnan(lv[i])) lv[i] = z[i];
    }
    p.series.push_back(series(crit == "bandwidth" ? "Bandwidth" : "Neal-Smith", dms, lv, {}, "linespoints", "", colour(0)));
  }
  f.panels = {p};
  keep(files, plot::write_figure(dir, "rating_vs_delay", f));
  return files;
}

Files write_sweep_plots(const fs::path& dir, const json& doc) {
  return write_rms_figure(dir, "rms_errors", doc["experiment"].get<std::string>() + ": RMSTE and RMSDE (90% CI)",
                          {{doc["compensator"].get<std::string>(), doc["points"]}});
}

Files write_simulate_plots(const fs::path& dir, const std::string& title, const sim::TimeHistory& h, double delay_s) {
  return write_time_history_figure(dir, "time_history", title, time_history_json(h, delay_s));
}

}  // namespace reckon::studies
