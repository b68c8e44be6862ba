// No allocation in the step loop: operator new is counted around
// Simulation::run() (its own executable, so the counting new stays here).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "airframe/catalogue.h"
#include "sim/experiment.h"
#include "test_ocm_model.h"

namespace {
std::atomic<long long> g_allocs{0};
}

void* operator new(std::size_t n) {
  ++g_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace reckon::sim {
namespace {

LoopConfig loop() {
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.task = load_named_task("mil1797a-1a");
  c.pilot.kind = PilotKind::neal_smith;
  c.pilot.gain = 1.0;
  c.pilot.lead_s = 0.3;
  c.delays.additional_s = 0.1;
  c.turbulence.kind = TurbulenceKind::von_karman_5_1;
  c.turbulence.sigma_w_m_s = 0.3;
  c.gust.peak_m_s = 1.2;
  c.plant.noise_theta_rad = 0.001;
  return c;
}

TEST(Allocation, UncompensatedRunDoesNotAllocate) {
  Simulation sim(loop());
  sim.run(1);  // warm-up
  const long long before = g_allocs.load();
  sim.run(2);
  EXPECT_EQ(g_allocs.load() - before, 0);
}

TEST(Allocation, CompensatedRunDoesNotAllocatePerStep) {
  LoopConfig c = loop();
  c.compensator = make_compensator_hook("kalman:measure=alpha-q-theta-kalman", c.aircraft, {});
  Simulation sim(c);
  sim.run(1);
  const long long before = g_allocs.load();
  sim.run(2);
  // 45 s task: 1350 display frames; anything per frame would show here.
  EXPECT_EQ(g_allocs.load() - before, 0) << "allocations in one compensated run (compensate's step)";
}

TEST(Allocation, OcmPilotWithRemnantOnForcingTaskDoesNotAllocate) {
  // The OCM pilot (its filter, predictor, delay lines and remnant streams)
  // on the random forcing task, through the ISAS prefilter.
  LoopConfig c = loop();
  c.aircraft = airframe::load_catalogue_aircraft("f8-dfbw-landing:isas");
  c.task = ocm_forcing_task(0.02, 1.0, 20.0);
  c.pilot.kind = PilotKind::ocm;
  c.pilot.ocm = testing::small_ocm_model();
  c.pilot.command_rms_rad = 0.02;
  c.pilot.rate_window_s = 1.0 / 30;
  Simulation sim(c);
  sim.run(1);
  const long long before = g_allocs.load();
  sim.run(2);
  EXPECT_EQ(g_allocs.load() - before, 0) << "allocations in one OCM run";
}

TEST(Allocation, VariableDelayTrackingAndDropoutsDoNotAllocate) {
  // Issue 7 items 7-8: a ramping delay, the tracking horizon (the gains
  // table is built at construction; set_horizon_s every frame) and a
  // dropout that loses the link.
  LoopConfig c = loop();
  c.delays.mode = AdditionalDelayMode::interpolated;
  c.compensator = make_compensator_hook("kalman:measure=alpha-q-theta-kalman", c.aircraft, {});
  c.link.added_delay = link::DelayProfile::points({{0.0, 0.1}, {10.0, 0.1}, {10.0, 0.4}, {45.0, 0.2}});
  c.link.dropouts = {{20.0, 22.0}};
  c.link.horizon = HorizonPolicy::tracking;
  Simulation sim(c);
  const RunResult warm = sim.run(1);
  ASSERT_EQ(warm.link.losses, 1);  // the dropout did lose the link
  const long long before = g_allocs.load();
  sim.run(2);
  EXPECT_EQ(g_allocs.load() - before, 0) << "allocations in one variable-delay run";
}

}  // namespace
}  // namespace reckon::sim
