// The in-process pass in real time (issue 13 items 1, 3): the conductor's
// pause holds the pass's clock and changes nothing the run computes.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "link/clock.h"
#include "sim/random.h"
#include "station/inprocess_flight.h"
#include "station/station_experiment.h"

namespace reckon::station {
namespace {

TEST(InProcessFlight, APauseHoldsTheClockAndChangesNoResult) {
  StationOptions o;
  o.headless = true;
  o.pilot = "crossover";
  o.duration_s = 1.0;
  o.delay_s = 0.1;
  o.compensator = "kalman";
  const StationExperiment se = station_experiment(o);
  const std::uint64_t seed = sim::derive_seed(se.experiment.seed, 0, 0);
  sim::Simulation flat_out(se.experiment.config), paced(se.experiment.config);
  const InProcessPassResult fast = InProcessFlight(flat_out, {}).fly(seed);

  std::atomic<bool> paused{false};
  InProcessPassOptions rt;
  rt.realtime = true;
  rt.paused = &paused;
  std::thread conductor([&] {
    link::sleep_until_s(link::monotonic_s() + 0.3);
    paused = true;
    link::sleep_until_s(link::monotonic_s() + 0.5);
    paused = false;
  });
  const double t0 = link::monotonic_s();
  const InProcessPassResult held = InProcessFlight(paced, rt).fly(seed);
  const double wall_s = link::monotonic_s() - t0;
  conductor.join();
  EXPECT_EQ(held.run.metrics.rmste_rad, fast.run.metrics.rmste_rad);
  EXPECT_EQ(held.run.metrics.rmsde_rad, fast.run.metrics.rmsde_rad);
  EXPECT_EQ(held.frames, 31);  // 1 s at 30 Hz, both ends
  // 1 s of pass plus the 0.5 s held (the pause is polled every 10 ms).
  EXPECT_GT(wall_s, 1.45);
  EXPECT_LT(wall_s, 1.75);
}

}  // namespace
}  // namespace reckon::station
