#include "sim/monte_carlo.h"

#include <atomic>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <thread>

#include "common/error.h"

namespace reckon::sim {

Summary summarise(const std::vector<double>& v) {
  Summary s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
    if (std::isfinite(s.std)) {
      boost::math::students_t dist(s.n - 1);
      s.ci90 = boost::math::quantile(dist, 0.95) * s.std / std::sqrt(static_cast<double>(s.n));
    } else {
      s.ci90 = s.std;
    }
  }
  return s;
}

std::vector<PointResult> run_points(const std::vector<PointSpec>& points, int runs, std::uint64_t seed, int threads,
                                    const std::function<void(long long, long long)>& progress) {
  if (runs < 1) throw InputError("runs", std::to_string(runs), "must be >= 1");
  if (threads < 1) throw InputError("--threads", std::to_string(threads), "must be >= 1");
  std::vector<PointResult> out(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    out[p].point_id = points[p].point_id;
    out[p].runs.resize(static_cast<std::size_t>(runs));
  }
  // Work unit: a chunk of runs of one point (a Simulation is built once per unit).
  const int chunk = std::max(1, std::min(runs, 16));
  struct Unit {
    std::size_t point;
    int first, last;
  };
  std::vector<Unit> units;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (int r = 0; r < runs; r += chunk) units.push_back({p, r, std::min(runs, r + chunk)});
  std::atomic<std::size_t> next{0};
  std::atomic<long long> done{0};
  std::mutex progress_mutex, error_mutex;
  std::exception_ptr error;
  const long long total = static_cast<long long>(points.size()) * runs;
  auto worker = [&] {
    try {
      std::size_t cached_point = static_cast<std::size_t>(-1);
      std::unique_ptr<Simulation> sim;
      for (;;) {
        const std::size_t u = next.fetch_add(1);
        if (u >= units.size()) break;
        const Unit& unit = units[u];
        if (unit.point != cached_point) {
          sim = std::make_unique<Simulation>(points[unit.point].config);
          cached_point = unit.point;
          out[unit.point].rmste_shift_s = sim->rmste_shift_s();
          out[unit.point].total_delay_s = points[unit.point].config.delays.total_s(points[unit.point].config.rates.display_hz);
        }
        for (int r = unit.first; r < unit.last; ++r)
          out[unit.point].runs[static_cast<std::size_t>(r)] =
              sim->run(derive_seed(seed, points[unit.point].point_id, static_cast<std::uint64_t>(r)));
        const long long d = done.fetch_add(unit.last - unit.first) + (unit.last - unit.first);
        if (progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          progress(d, total);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(units.size());
    }
  };
  const int n_threads = std::min<int>(threads, static_cast<int>(std::max<std::size_t>(1, units.size())));
  if (n_threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < n_threads; ++k) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  if (error) std::rethrow_exception(error);
  return out;
}

PointSummary summarise(const PointResult& r) {
  constexpr double deg = 180.0 / std::numbers::pi;
  std::vector<double> te, de, pd, pa, os;
  PointSummary s;
  for (const RunResult& run : r.runs) {
    te.push_back(run.metrics.rmste_rad * deg);
    de.push_back(run.metrics.rmsde_rad * deg);
    pd.push_back(run.metrics.pct_desired);
    pa.push_back(run.metrics.pct_adequate);
    os.push_back(run.metrics.overshoot_pct);
    s.pio_runs += run.metrics.pio ? 1 : 0;
    s.diverged_runs += run.metrics.diverged ? 1 : 0;
    s.saturated_runs += run.pilot_saturated ? 1 : 0;
  }
  s.rmste_deg = summarise(te);
  s.rmsde_deg = summarise(de);
  s.pct_desired = summarise(pd);
  s.pct_adequate = summarise(pa);
  s.overshoot_pct = summarise(os);
  return s;
}

}  // namespace reckon::sim
