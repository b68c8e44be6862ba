// No allocation in the step loop: Simulation::run() is guarded after
// construction by tests/support's AllocationGuard, which counts malloc &
// co. as well as operator new (Eigen::MatrixXd allocates through malloc).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "airframe/catalogue.h"
#include "sim/experiment.h"
#include "support/alloc_guard.h"
#include "test_ocm_model.h"

namespace reckon::sim {
namespace {

using reckon::testing::AllocationGuard;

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
  AllocationGuard guard;
  sim.run(1);
  sim.run(2);
  EXPECT_EQ(guard.count(), 0) << "allocations in two uncompensated runs";
}

TEST(Allocation, CompensatedRunDoesNotAllocatePerStep) {
  LoopConfig c = loop();
  c.compensator = make_compensator_hook("kalman:measure=alpha-q-theta-kalman", c.aircraft, {});
  Simulation sim(c);
  AllocationGuard guard;
  sim.run(1);
  sim.run(2);
  // 45 s task: 1350 display frames a run; anything per frame would show here.
  EXPECT_EQ(guard.count(), 0) << "allocations in two compensated runs (compensate's step)";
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
  AllocationGuard guard;
  sim.run(1);
  sim.run(2);
  EXPECT_EQ(guard.count(), 0) << "allocations in two OCM runs";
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
  AllocationGuard guard;
  const RunResult first = sim.run(1);
  sim.run(2);
  const auto allocations = guard.count();
  ASSERT_EQ(first.link.losses, 1);  // the dropout did lose the link
  EXPECT_EQ(allocations, 0) << "allocations in two variable-delay runs";
}

TEST(Allocation, GuardFailsOnAnInjectedEigenTemporary) {
  // The same guarded loop with one dynamic-size Eigen temporary made inside
  // the guard (what a MatrixXd expression in a step would do): counted.
  Simulation sim(loop());
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(3, 3) * 2.0;
  AllocationGuard guard;
  const RunResult r = sim.run(1);
  const Eigen::MatrixXd temporary = a * a;
  const auto allocations = guard.count();
  EXPECT_DOUBLE_EQ(temporary.trace(), 12.0);
  EXPECT_GT(r.metrics.rmste_rad, 0.0);
  EXPECT_GE(allocations, 1) << "the guard missed a MatrixXd temporary";
}

}  // namespace
}  // namespace reckon::sim
