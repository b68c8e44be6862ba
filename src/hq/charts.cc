#include "hq/charts.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/output_file.h"
#include "hq/bandwidth_levels.h"
#include "plot/chart.h"
#include "plot/gnuplot.h"

namespace reckon::hq {

namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' ? '\'' : c);
  return out + "\"";
}

void write_traces(const fs::path& data, const std::vector<ChartTrace>& traces) {
  std::ofstream out = open_output_file("--plot", data.string());
  for (const auto& t : traces) {
    out << "# " << t.label << "\n";
    for (std::size_t i = 0; i < t.x.size(); ++i) out << t.x[i] << " " << t.y[i] << " " << t.delay_s[i] * 1000 << "\n";
    out << "\n\n";
  }
  close_output_file(out, "--plot", data.string());
}

std::vector<fs::path> render(const fs::path& dir, const std::string& stem, const std::string& body) {
  make_output_folder("--plot", dir.string());
  std::vector<fs::path> images;
  for (const std::string term : {"png", "svg"}) {
    const fs::path image = dir / (stem + "." + term);
    const fs::path script = dir / (stem + "." + term + ".gp");
    std::ostringstream gp;
    gp << (term == "png" ? "set terminal pngcairo size 900,700 enhanced font 'Sans,10'\n"
                         : "set terminal svg size 900,700 enhanced font 'Sans,10'\n");
    gp << "set output " << quoted(image.string()) << "\n" << body;
    write_output_file("--plot", script.string(), gp.str());
    // On gnuplot's stdin through plot's runner, never through a shell.
    if (!plot::run_gnuplot(gp.str()).ok()) throw NumericalError("gnuplot failed (or is not installed) on " + script.string());
    images.push_back(image);
  }
  return images;
}

std::string trace_plots(const fs::path& data, const std::vector<ChartTrace>& traces) {
  std::ostringstream s;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    // Each trace its own colour and marker shape, the earlier lines wider, so
    // that coincident traces (two compensators that agree) stay visible.
    char lw[16];
    std::snprintf(lw, sizeof lw, "%.1f", std::max(1.0, 3.0 - 0.5 * static_cast<double>(i)));
    s << ", " << quoted(data.string()) << " index " << i << " using 1:2 with linespoints lw " << lw << " lc rgb '"
      << plot::series_colour(i) << "'" << plot::marker_options(i) << " title " << quoted(traces[i].label);
  }
  return s.str();
}

}  // namespace

std::vector<fs::path> write_bandwidth_chart(const fs::path& dir, const std::string& stem, const std::string& title,
                                            Category category, const std::vector<ChartTrace>& traces) {
  make_output_folder("--plot", dir.string());
  const fs::path data = dir / (stem + ".dat");
  write_traces(data, traces);
  const fs::path bounds = dir / (stem + "_levels.dat");
  {
    std::ofstream out = open_output_file("--plot", bounds.string());
    for (const auto& b : bandwidth_boundaries(category).boundaries) {
      out << "# Level " << b.level << " boundary\n";
      for (const auto& p : b.points) out << p.omega_bw_rad_s << " " << p.tau_p_s << "\n";
      out << 20.0 << " " << b.points.back().tau_p_s << "\n\n\n";  // the ceiling, drawn to the right edge
    }
    close_output_file(out, "--plot", bounds.string());
  }
  std::ostringstream body;
  body << "set title " << quoted(title + " (Category " + to_string(category) + ")") << "\n"
       << "set xlabel 'omega_{BW} (rad/s)'\nset ylabel 'tau_p (s)'\nset grid\nset key outside right\n"
       << "set xrange [0:12]\nset yrange [0:*]\n"
       << "set label 1 'Level 1' at 9,0.02\nset label 2 'Level 2' at 4,0.1\nset label 3 'Level 3' at 1,0.25\n"
       << "plot " << quoted(bounds.string()) << " index 0 using 1:2 with lines lw 3 lc rgb 'black' title 'Level 1/2', "
       << quoted(bounds.string()) << " index 1 using 1:2 with lines lw 3 dt 2 lc rgb 'black' title 'Level 2/3'"
       << trace_plots(data, traces) << "\n";
  return render(dir, stem, body.str());
}

std::vector<fs::path> write_neal_smith_chart(const fs::path& dir, const std::string& stem, const std::string& title,
                                             const NealSmithBoundaries& b, const std::vector<ChartTrace>& traces) {
  make_output_folder("--plot", dir.string());
  const fs::path data = dir / (stem + ".dat");
  write_traces(data, traces);
  const fs::path bounds = dir / (stem + "_levels.dat");
  {
    std::ofstream out = open_output_file("--plot", bounds.string());
    out << "# Level 1/2\n";
    for (const auto& p : b.level12) out << p.compensation_deg << " " << p.resonance_db << "\n";
    out << "\n\n# Level 2/3\n";
    for (const auto& p : b.level23) out << p.compensation_deg << " " << p.resonance_db << "\n";
    out << "\n";
    close_output_file(out, "--plot", bounds.string());
  }
  std::ostringstream body;
  body << "set title " << quoted(title + " (Neal-Smith, '" + b.name + "' boundaries)") << "\n"
       << "set xlabel 'pilot compensation (deg)'\nset ylabel '|theta/theta_c|_{max} (dB)'\nset grid\nset key outside right\n"
       << "set xrange [-60:100]\nset yrange [-20:30]\n"
       << "set label 1 'Level 1' at -5,0\nset label 2 'Level 2' at 20,7\nset label 3 'Level 3' at 20,16\n"
       << "plot " << quoted(bounds.string()) << " index 0 using 1:2 with lines lw 3 lc rgb 'black' title 'Level 1/2', "
       << quoted(bounds.string()) << " index 1 using 1:2 with lines lw 3 dt 2 lc rgb 'black' title 'Level 2/3'"
       << trace_plots(data, traces) << "\n";
  return render(dir, stem, body.str());
}

}  // namespace reckon::hq
