#include "identify/flight_data.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/input_file.h"
#include "common/number.h"
#include "common/output_file.h"

namespace reckon::identify {

namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) {
    while (!c.empty() && (c.back() == '\r' || c.back() == ' ')) c.pop_back();
    while (!c.empty() && c.front() == ' ') c.erase(0, 1);
    cells.push_back(c);
  }
  return cells;
}

double spread(const std::vector<double>& v) {
  double lo = v.front(), hi = v.front();
  for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
  return hi - lo;
}

}  // namespace

FlightData read_flight_data_csv(std::istream& in, const std::string& source) {
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    header = split(line);
    break;
  }
  if (header.empty()) throw InputError("flight_data.file", source, "no header row");
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"t_s", "elevator_deg", "alpha_deg", "q_deg_s"})
    if (!col.count(need)) throw InputError(need, source, "column missing from the header");
  const bool theta = col.count("theta_deg") > 0;
  const bool nz = col.count("nz_g") > 0;

  FlightData d;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line);
    auto cell = [&](const std::string& name) {
      const std::size_t i = col.at(name);
      const std::string text = i < cells.size() ? cells[i] : std::string();
      const auto v = to_finite_number(text);
      if (!v) throw InputError(name, "'" + text + "' (" + source + " line " + std::to_string(row) + ")", "not a finite number");
      return *v;
    };
    d.t_s.push_back(cell("t_s"));
    d.elevator_rad.push_back(cell("elevator_deg") * kRadPerDeg);
    d.alpha_rad.push_back(cell("alpha_deg") * kRadPerDeg);
    d.q_rad_s.push_back(cell("q_deg_s") * kRadPerDeg);
    if (theta) d.theta_rad.push_back(cell("theta_deg") * kRadPerDeg);
    if (nz) d.nz_g.push_back(cell("nz_g"));
  }
  validate(d, source);
  return d;
}

FlightData load_flight_data_csv(const std::string& path) {
  std::istringstream in(read_input_file("flight_data.file", path));
  return read_flight_data_csv(in, path);
}

void write_flight_data_csv(const std::string& path, const FlightData& d) {
  std::ofstream out = open_output_file("flight_data.csv", path);
  out.precision(10);
  out << "t_s,elevator_deg,alpha_deg,q_deg_s" << (d.has_theta() ? ",theta_deg" : "") << (d.has_nz() ? ",nz_g" : "")
      << "\n";
  for (std::size_t k = 0; k < d.t_s.size(); ++k) {
    out << d.t_s[k] << "," << d.elevator_rad[k] / kRadPerDeg << "," << d.alpha_rad[k] / kRadPerDeg << ","
        << d.q_rad_s[k] / kRadPerDeg;
    if (d.has_theta()) out << "," << d.theta_rad[k] / kRadPerDeg;
    if (d.has_nz()) out << "," << d.nz_g[k];
    out << "\n";
  }
  close_output_file(out, "flight_data.csv", path);
}

void validate(const FlightData& d, const std::string& source) {
  const std::size_t n = d.t_s.size();
  if (n < static_cast<std::size_t>(kMinSamples))
    throw InputError("t_s", std::to_string(n) + " samples (" + source + ")",
                     "too short: at least " + std::to_string(kMinSamples) + " samples are needed");
  RECKON_DEMAND(d.elevator_rad.size() == n && d.alpha_rad.size() == n && d.q_rad_s.size() == n &&
                    (d.theta_rad.empty() || d.theta_rad.size() == n) && (d.nz_g.empty() || d.nz_g.size() == n),
                "flight data columns of differing lengths");
  auto finite = [&](const std::vector<double>& v, const char* name) {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k]))
        throw InputError(name, format_number(v[k]) + " (sample " + std::to_string(k) + ")", "not a finite number");
  };
  finite(d.t_s, "t_s");
  finite(d.elevator_rad, "elevator_deg");
  finite(d.alpha_rad, "alpha_deg");
  finite(d.q_rad_s, "q_deg_s");
  finite(d.theta_rad, "theta_deg");
  finite(d.nz_g, "nz_g");
  const double duration = d.t_s.back() - d.t_s.front();
  if (!(duration >= kMinDuration_s))
    throw InputError("t_s", format_number(duration) + " s (" + source + ")",
                     "too short: at least " + format_number(kMinDuration_s) + " s are needed");
  // The discrete model holds the elevator over one uniform step.
  const double dt = d.dt_s();
  for (std::size_t k = 1; k < n; ++k)
    if (std::abs(d.t_s[k] - d.t_s[k - 1] - dt) > 0.01 * dt)
      throw InputError("t_s", format_number(d.t_s[k]) + " (sample " + std::to_string(k) + ")",
                       "time must increase in uniform steps of " + format_number(dt) + " s");
  if (spread(d.elevator_rad) < 1e-3 * kRadPerDeg)
    throw InputError("elevator_deg", "constant (" + source + ")", "no excitation: the elevator does not move");
}

}  // namespace reckon::identify
