#include "identify/fit_figures.h"

#include <cmath>

#include "plot/chart.h"

namespace reckon::identify {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
const char* const kMeasured = "#000000";
const char* const kModel = "#d62728";

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * k;
  return out;
}

plot::Series line(const std::string& label, const std::vector<double>& x, std::vector<double> y, const char* colour,
                  const std::string& dash, double width, const std::string& style = "lines") {
  plot::Series s;
  s.label = label;
  s.x = x;
  s.y = std::move(y);
  s.color = colour;
  s.dash = dash;
  s.width = width;
  s.style = style;
  return s;
}

plot::Panel overlay(const std::string& ylabel, const std::vector<double>& t, const std::vector<double>& measured,
                    const std::vector<double>& model) {
  plot::Panel p;
  p.xlabel = "t (s)";
  p.ylabel = ylabel;
  p.series = {line("measured", t, measured, kMeasured, "", 1.5), line("identified model", t, model, kModel, "2", 2.0)};
  return p;
}

std::vector<std::filesystem::path> both(const plot::FigureFiles& f) { return {f.svg, f.png}; }

}  // namespace

std::vector<std::filesystem::path> write_identification_figure(const std::filesystem::path& dir,
                                                               const std::string& title, const FlightData& d,
                                                               const ModelResponse& m) {
  plot::Figure f;
  f.title = title;
  f.panels.push_back(overlay("alpha (deg)", d.t_s, scaled(d.alpha_rad, kDeg), scaled(m.alpha_rad, kDeg)));
  f.panels.push_back(overlay("q (deg/s)", d.t_s, scaled(d.q_rad_s, kDeg), scaled(m.q_rad_s, kDeg)));
  if (d.has_theta()) f.panels.push_back(overlay("theta (deg)", d.t_s, scaled(d.theta_rad, kDeg), scaled(m.theta_rad, kDeg)));
  if (d.has_nz()) f.panels.push_back(overlay("n_z (g)", d.t_s, d.nz_g, m.nz_g));
  plot::Panel e;
  e.xlabel = "t (s)";
  e.ylabel = "elevator (deg)";
  e.series = {line("elevator (input)", d.t_s, scaled(d.elevator_rad, kDeg), "#1f77b4", "", 1.5, "steps")};
  f.panels.push_back(e);
  f.height_px = 170 * static_cast<int>(f.panels.size()) + 80;
  return both(plot::write_figure(dir, "identification", f));
}

std::vector<std::filesystem::path> write_loes_figure(const std::filesystem::path& dir, const std::string& title,
                                                     const LoesFit& fit) {
  std::vector<double> w, g, ph, wl, gl, phl;
  for (const auto& p : fit.higher_order) {
    w.push_back(p.w_rad_s);
    g.push_back(p.gain_db);
    ph.push_back(p.phase_deg);
  }
  // The LOES's own analytic response, densely, across the fit range.
  const double w0 = fit.higher_order.front().w_rad_s, w1 = fit.higher_order.back().w_rad_s;
  for (int i = 0; i <= 200; ++i) {
    const double wi = w0 * std::pow(w1 / w0, i / 200.0);
    const FrequencyPoint p = loes_response(fit.loes, fit.form, wi);
    wl.push_back(wi);
    gl.push_back(p.gain_db);
    phl.push_back(p.phase_deg);
  }
  plot::Figure f;
  f.title = title;
  f.height_px = 650;
  plot::Panel a, b;
  a.xlabel = b.xlabel = "w (rad/s)";
  a.log_x = b.log_x = true;
  a.ylabel = "gain (dB)";
  b.ylabel = "phase (deg)";
  a.series = {line("higher order (fit points)", w, g, kMeasured, "", 1.5, "linespoints"),
              line("LOES", wl, gl, kModel, "2", 2.0)};
  b.series = {line("higher order (fit points)", w, ph, kMeasured, "", 1.5, "linespoints"),
              line("LOES", wl, phl, kModel, "2", 2.0)};
  f.panels = {a, b};
  return both(plot::write_figure(dir, "loes", f));
}

}  // namespace reckon::identify
