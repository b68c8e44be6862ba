#include "plot/chart.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/output_file.h"
#include "plot/gnuplot.h"

namespace reckon::plot {

namespace fs = std::filesystem;

namespace {

// A gnuplot string literal: double quotes inside become single ones.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' ? '\'' : c);
  return out + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string range(const std::optional<double>& lo, const std::optional<double>& hi) {
  return "[" + (lo ? number(*lo) : std::string("*")) + ":" + (hi ? number(*hi) : std::string("*")) + "]";
}

}  // namespace

Marker series_marker(std::size_t index) {
  static const Marker cycle[] = {{7, 0.8}, {4, 1.5}, {8, 2.6}, {12, 1.5}, {6, 2.2}, {10, 1.9}};
  return cycle[index % (sizeof cycle / sizeof cycle[0])];
}

std::string series_colour(std::size_t index) {
  static const char* palette[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  return palette[index % (sizeof palette / sizeof palette[0])];
}

std::string marker_options(std::size_t index) {
  const Marker m = series_marker(index);
  return " pt " + std::to_string(m.point_type) + " ps " + number(m.size);
}

std::string figure_script(const Figure& fig, const std::string& terminal, const fs::path& output) {
  std::ostringstream gp;
  // Series data first, as named data blocks ($d_P_S), one per series.
  for (std::size_t p = 0; p < fig.panels.size(); ++p)
    for (std::size_t s = 0; s < fig.panels[p].series.size(); ++s) {
      const Series& se = fig.panels[p].series[s];
      if (se.x.size() != se.y.size() || (!se.y_error.empty() && se.y_error.size() != se.y.size()))
        throw InputError("plot.series", se.label, "x, y (and y_error) differ in length");
      gp << "$d_" << p << "_" << s << " << EOD\n";
      for (std::size_t i = 0; i < se.x.size(); ++i) {
        gp << number(se.x[i]) << " " << number(se.y[i]);
        if (!se.y_error.empty()) gp << " " << number(se.y_error[i]);
        gp << "\n";
      }
      gp << "EOD\n";
    }
  gp << "set terminal " << (terminal == "png" ? "pngcairo" : "svg") << " size " << fig.width_px << ","
     << fig.height_px << " enhanced font 'Sans,10' background rgb 'white'\n";
  gp << "set output " << quoted(output.string()) << "\n";
  gp << "set datafile missing 'NaN'\n";
  const std::size_t n = fig.panels.size();
  if (n > 1) gp << "set multiplot layout " << n << ",1 title " << quoted(fig.title) << "\n";
  for (std::size_t p = 0; p < n; ++p) {
    const Panel& pa = fig.panels[p];
    if (n == 1) gp << "set title " << quoted(fig.title) << "\n";
    gp << "set grid\nset key outside right\n";
    gp << (pa.log_x ? "set logscale x\n" : "unset logscale x\n");
    gp << "set xlabel " << quoted(pa.xlabel) << "\nset ylabel " << quoted(pa.ylabel) << "\n";
    // gnuplot refuses to autoscale an axis with no finite point: a panel of
    // undefined values (a criterion without a solution) is drawn empty.
    bool finite_x = false, finite_y = false;
    for (const Series& se : pa.series)
      for (std::size_t i = 0; i < se.x.size(); ++i)
        if (std::isfinite(se.x[i]) && std::isfinite(se.y[i])) finite_x = finite_y = true;
    for (const Rule& r : pa.rules) finite_y = finite_y || std::isfinite(r.y);
    const auto x_lo = pa.x_min ? pa.x_min : (finite_x ? std::nullopt : std::optional<double>(pa.log_x ? 0.1 : 0.0));
    const auto x_hi = pa.x_max ? pa.x_max : (finite_x ? std::nullopt : std::optional<double>(pa.log_x ? 10.0 : 1.0));
    const auto y_lo = pa.y_min ? pa.y_min : (finite_y ? std::nullopt : std::optional<double>(0.0));
    const auto y_hi = pa.y_max ? pa.y_max : (finite_y ? std::nullopt : std::optional<double>(1.0));
    gp << "set xrange " << range(x_lo, x_hi) << "\nset yrange " << range(y_lo, y_hi) << "\n";
    std::vector<std::string> items;
    for (std::size_t s = 0; s < pa.series.size(); ++s) {
      const Series& se = pa.series[s];
      std::ostringstream it;
      if (se.y_error.empty()) it << "$d_" << p << "_" << s << " using 1:2 with " << se.style;
      else it << "$d_" << p << "_" << s << " using 1:2:3 with yerrorlines";
      it << " lw " << number(se.width);
      if (!se.dash.empty()) it << " dt " << se.dash;
      if (!se.color.empty()) it << " lc rgb " << quoted(se.color);
      if (se.style.find("points") != std::string::npos) it << marker_options(s);
      it << " title " << quoted(se.label);
      items.push_back(it.str());
    }
    for (const Rule& r : pa.rules)
      items.push_back(number(r.y) + " with lines lw 1.5 dt 3 lc rgb 'black' title " + quoted(r.label));
    if (items.empty()) items.push_back("NaN notitle");
    gp << "plot ";
    for (std::size_t i = 0; i < items.size(); ++i) gp << (i ? ", " : "") << items[i];
    gp << "\n";
  }
  if (n > 1) gp << "unset multiplot\n";
  gp << "set output\n";
  return gp.str();
}

FigureFiles write_figure(const fs::path& dir, const std::string& stem, const Figure& fig) {
  make_output_folder("plot.dir", dir.string());
  FigureFiles files{dir / (stem + ".png"), dir / (stem + ".svg")};
  for (const auto& [term, path] : {std::pair{std::string("svg"), files.svg}, std::pair{std::string("png"), files.png}}) {
    const GnuplotRun run = run_gnuplot(figure_script(fig, term, path));
    if (!run.ok()) throw NumericalError("gnuplot failed (or is not installed) drawing " + path.string() + ": " + run.output);
  }
  return files;
}

std::string inline_svg(const std::string& svg, const std::string& prefix) {
  std::string s = svg;
  const auto start = s.find("<svg");
  if (start != std::string::npos) s.erase(0, start);
  // ids and the references to them: id='X', href='#X', url(#X).
  auto replace_all = [&s](const std::string& from, const std::string& to) {
    for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size()) s.replace(pos, from.size(), to);
  };
  replace_all("id='", "id='" + prefix);
  replace_all("id=\"", "id=\"" + prefix);
  replace_all("href='#", "href='#" + prefix);
  replace_all("href=\"#", "href=\"#" + prefix);
  replace_all("url(#", "url(#" + prefix);
  return s;
}

}  // namespace reckon::plot
