#pragma once
// Monte Carlo runner: runs x grid points spread over threads. Run r of point
// p uses the random streams of derive_seed(seed, point_id, r), so results
// are bit-identical whatever the thread count or the shard.
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/engine.h"

namespace reckon::sim {

struct Summary {
  int n = 0;
  double mean = 0, std = 0, ci90 = 0;  // ci90: half-width, t-distribution (thesis convention, 90 %)
};
Summary summarise(const std::vector<double>& v);

struct PointResult {
  std::uint64_t point_id = 0;
  std::vector<RunResult> runs;
  double rmste_shift_s = 0;
  double total_delay_s = 0;
};

struct PointSpec {
  std::uint64_t point_id = 0;  // global index in the full grid (seeds)
  LoopConfig config;
};

// progress(done, total) is called from worker threads (serialised).
std::vector<PointResult> run_points(const std::vector<PointSpec>& points, int runs, std::uint64_t seed, int threads,
                                    const std::function<void(long long, long long)>& progress = {});

struct PointSummary {
  Summary rmste_deg, rmsde_deg, pct_desired, pct_adequate, overshoot_pct;
  int pio_runs = 0, diverged_runs = 0, saturated_runs = 0;
};
PointSummary summarise(const PointResult& r);

}  // namespace reckon::sim
