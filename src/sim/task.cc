#include "sim/task.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/data_dir.h"
#include "common/error.h"
#include "common/number.h"

namespace reckon::sim {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}
}  // namespace

double Task::command_at(double t) const {
  if (t_s.empty()) return 0.0;
  if (t < t_s.front()) return command_rad.front();
  if (t >= t_s.back()) return command_rad.back();
  // Last row with time <= t.
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const auto i = static_cast<std::size_t>(it - t_s.begin());  // first row with time > t
  const double t0 = t_s[i - 1], t1 = t_s[i];
  const double c0 = command_rad[i - 1], c1 = command_rad[i];
  if (t1 == t0) return c1;
  return c0 + (c1 - c0) * (t - t0) / (t1 - t0);
}

std::vector<Task::StepEvent> Task::steps() const {
  std::vector<StepEvent> out;
  for (std::size_t i = 1; i < t_s.size(); ++i)
    if (t_s[i] == t_s[i - 1] && command_rad[i] != command_rad[i - 1])
      out.push_back({t_s[i], command_rad[i - 1], command_rad[i]});
  return out;
}

void Task::validate() const {
  if (t_s.size() < 2) throw InputError("task " + name, std::to_string(t_s.size()) + " rows", "needs at least 2 rows");
  if (t_s.size() != command_rad.size() || t_s.size() != segment.size())
    throw InputError("task " + name, "columns", "have different lengths");
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (!std::isfinite(t_s[i]) || !std::isfinite(command_rad[i]))
      throw InputError("task " + name + " row " + std::to_string(i + 1), "NaN", "must be finite");
    if (i > 0 && t_s[i] < t_s[i - 1])
      throw InputError("task " + name + " row " + std::to_string(i + 1) + " time_s", format_number(t_s[i]),
                       "times must not decrease");
  }
  if (t_s.front() != 0.0) throw InputError("task " + name + " row 1 time_s", format_number(t_s.front()), "must be 0");
}

Task load_task_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("task file", path.string(), "cannot be read");
  Task task;
  task.name = path.stem().string();
  task.source = path.string();
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string l = trim(line);
    if (l.empty()) continue;
    if (l[0] == '#') {
      const std::string body = trim(l.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;
      const std::string key = trim(body.substr(0, colon)), value = trim(body.substr(colon + 1));
      if (key == "name") task.name = value;
      else if (key == "label") task.label = value;
      else if (key == "synthetic") task.synthetic = (value == "true" || value == "yes" || value == "1");
      continue;
    }
    std::vector<std::string> cols;
    std::stringstream ss(l);
    std::string c;
    while (std::getline(ss, c, ',')) cols.push_back(trim(c));
    const std::string where = path.filename().string() + ":" + std::to_string(lineno);
    if (!header) {
      if (cols.size() < 2 || cols[0] != "time_s" || cols[1] != "command_deg")
        throw InputError(where + " header", l, "must start with time_s,command_deg[,segment]");
      header = true;
      continue;
    }
    if (cols.size() < 2) throw InputError(where, l, "needs time_s,command_deg[,segment]");
    const auto t_read = to_finite_number(cols[0]), cmd_read = to_finite_number(cols[1]);
    if (!t_read) throw InputError(where + " time_s", cols[0], "is not a number");
    if (!cmd_read) throw InputError(where + " command_deg", cols[1], "is not a number");
    const double t = *t_read, cmd = *cmd_read;
    task.t_s.push_back(t);
    task.command_rad.push_back(cmd * kRadPerDeg);
    task.segment.push_back(cols.size() > 2 ? cols[2] : "");
  }
  if (!header) throw InputError("task file", path.string(), "has no time_s,command_deg header");
  if (task.label.empty()) task.label = task.synthetic ? "SYNTHETIC " + task.name : task.name;
  task.validate();
  return task;
}

std::filesystem::path task_dir() { return data_dir() / "tasks"; }

std::vector<std::string> task_names() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(task_dir(), ec))
    if (e.path().extension() == ".csv") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

Task load_named_task(const std::string& name) {
  const auto p = task_dir() / (name + ".csv");
  if (!std::filesystem::exists(p)) {
    std::string known = "smoothed_step, gust_rejection, sum_of_sines";
    for (const auto& n : task_names()) known += ", " + n;
    throw InputError("task.name", name, "unknown task; known: " + known);
  }
  return load_task_file(p);
}

namespace {
Task sampled(const std::string& name, double duration_s, double dt, auto f) {
  if (!(duration_s > 0) || !std::isfinite(duration_s))
    throw InputError("task.duration_s", format_number(duration_s), "must be > 0");
  Task t;
  t.name = name;
  t.label = name;
  t.source = "built-in";
  const auto n = static_cast<std::size_t>(std::ceil(duration_s / dt));
  for (std::size_t i = 0; i <= n; ++i) {
    const double ti = std::min(duration_s, static_cast<double>(i) * dt);
    t.t_s.push_back(ti);
    t.command_rad.push_back(f(ti));
    t.segment.push_back("sampled");
  }
  return t;
}
}  // namespace

Task smoothed_step_task(double A, double w, double start, double duration_s) {
  if (!(w > 0)) throw InputError("task.omega_rad_s", format_number(w), "must be > 0");
  if (!(start >= 0)) throw InputError("task.start_s", format_number(start), "must be >= 0");
  return sampled("smoothed_step", duration_s, 0.005, [=](double t) {
    if (t <= start) return 0.0;
    const double x = w * (t - start);
    return x >= std::numbers::pi ? A : 0.5 * A * (1 - std::cos(x));
  });
}

Task gust_rejection_task(double duration_s) {
  Task t;
  t.name = "gust_rejection";
  t.label = "gust_rejection";
  t.source = "built-in";
  if (!(duration_s > 0)) throw InputError("task.duration_s", format_number(duration_s), "must be > 0");
  t.t_s = {0.0, duration_s};
  t.command_rad = {0.0, 0.0};
  t.segment = {"hold", "hold"};
  return t;
}

Task ocm_forcing_task(double sigma_rad, double bandwidth_rad_s, double duration_s) {
  if (!(sigma_rad > 0) || !std::isfinite(sigma_rad))
    throw InputError("task.sigma_deg", format_number(sigma_rad * 180 / 3.141592653589793), "must be finite and > 0");
  if (!(bandwidth_rad_s > 0) || !std::isfinite(bandwidth_rad_s))
    throw InputError("task.bandwidth_rad_s", format_number(bandwidth_rad_s), "must be finite and > 0");
  Task t = gust_rejection_task(duration_s);
  t.name = "ocm_forcing";
  t.label = "ocm_forcing (Butterworth-filtered white noise, omega_w " + format_number(bandwidth_rad_s) + " rad/s)";
  t.forcing_bandwidth_rad_s = bandwidth_rad_s;
  t.forcing_sigma_rad = sigma_rad;
  return t;
}

Task sum_of_sines_task(const std::vector<double>& a, const std::vector<double>& w, double duration_s) {
  if (a.size() != w.size() || a.empty())
    throw InputError("task.amplitudes_deg", std::to_string(a.size()) + " values",
                     "must match omegas_rad_s (" + std::to_string(w.size()) + ") and not be empty");
  for (double wi : w)
    if (!(wi > 0)) throw InputError("task.omegas_rad_s", format_number(wi), "must be > 0");
  return sampled("sum_of_sines", duration_s, 0.005, [&](double t) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * std::sin(w[i] * t);
    return s;
  });
}

}  // namespace reckon::sim
