// The engine: exact ZOH plant, delays, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "lti/connect.h"
#include "lti/time_response.h"
#include "sim/engine.h"
#include "sim/monte_carlo.h"

namespace reckon::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Task step_task(double at_s, double value, double duration) {
  Task t;
  t.name = "step";
  t.label = "step";
  t.t_s = {0.0, at_s, at_s, duration};
  t.command_rad = {0.0, 0.0, value, value};
  t.segment = {"hold", "step", "hold", "hold"};
  return t;
}

LoopConfig open_loop_step(double stick) {
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.open_loop = true;
  c.pilot.gain = 1.0;
  c.task = step_task(0.0, stick, 5.0);
  c.plant.deadband = false;
  c.plant.limits = false;
  c.delays.uplink_s = 0.0;
  c.delays.downlink_s = 0.0;
  c.delays.additional_s = 0.0;
  return c;
}

TEST(Engine, ZohPlantMatchesLtiStepResponse) {
  // Open loop, stick step of 0.05 from t = 0, no delays: theta on the stick
  // grid must equal lti::step_response of pilot_model() (no baseline delay)
  // exactly (ZOH of a step is exact), with the stick sampled at t = 0.
  LoopConfig c = open_loop_step(0.05);
  Simulation sim(c);
  TimeHistory h;
  sim.run(1, &h);
  lti::StateSpace pm = c.aircraft.pilot_model();
  pm.set_delay_s(0.0);
  std::vector<double> t(h.t.begin(), h.t.end());
  const lti::Matrix y = lti::step_response(pm, t);
  double worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::abs(h.theta[k] - 0.05 * y(0, static_cast<Eigen::Index>(k))));
  EXPECT_LT(worst, 1e-12 * std::max(1.0, std::abs(h.theta.back())));
  EXPECT_GT(std::abs(h.theta.back()), 0.01);  // it moved
}

TEST(Engine, StickPrefilterIsPartOfTheExactZohPlant) {
  // F-8 DFBW landing, ISAS mode: prefilter 50/(s+50) in front of the SAS
  // loop. theta on the stick grid equals lti::step_response of pilot_model()
  // (which chains -K_G, the prefilter and the pitch model) exactly.
  LoopConfig c = open_loop_step(0.05);
  c.aircraft = airframe::load_catalogue_aircraft("f8-dfbw-landing:isas");
  ASSERT_FALSE(c.aircraft.active_mode()->prefilters.empty());
  Simulation sim(c);
  TimeHistory h;
  sim.run(1, &h);
  lti::StateSpace pm = c.aircraft.pilot_model();
  pm.set_delay_s(0.0);
  const std::vector<double> t(h.t.begin(), h.t.end());
  const lti::Matrix y = lti::step_response(pm, t);
  // Without the prefilter (the same SAS loop fed directly) the response differs.
  const lti::Matrix y_bare = lti::step_response(lti::series(lti::gain(lti::Matrix::Constant(1, 1, -c.aircraft.stick_gain)),
                                                            c.aircraft.pitch_model()), t);
  double worst = 0, prefilter_effect = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    worst = std::max(worst, std::abs(h.theta[k] - 0.05 * y(0, i)));
    prefilter_effect = std::max(prefilter_effect, std::abs(0.05 * (y(0, i) - y_bare(0, i))));
  }
  EXPECT_LT(worst, 1e-12 * std::max(1.0, std::abs(h.theta.back())));
  EXPECT_GT(prefilter_effect, 1e3 * worst + 1e-6);  // the check can see the prefilter
}

TEST(Engine, UplinkDelayShiftsResponseExactly) {
  // 150 ms uplink = 18 stick periods: theta(t) = undelayed theta(t - 0.15).
  LoopConfig c0 = open_loop_step(0.05), c1 = c0;
  c1.delays.uplink_s = 0.15;
  TimeHistory h0, h1;
  Simulation(c0).run(1, &h0);
  Simulation(c1).run(1, &h1);
  for (std::size_t k = 18; k < h1.t.size(); ++k) ASSERT_NEAR(h1.theta[k], h0.theta[k - 18], 1e-13) << k;
  for (std::size_t k = 0; k <= 18; ++k) ASSERT_EQ(h1.theta[k], 0.0);
}

TEST(Engine, DisplayShowsFrameQuantisedDelayedPitch) {
  // theta_D at display frames is theta at (frame time - downlink - N/30) .
  LoopConfig c = open_loop_step(0.05);
  c.delays.downlink_s = 0.0;
  c.delays.additional_s = 0.1;  // 3 frames
  c.delays.interpolation = DelayInterpolation::hold;
  c.rates.telemetry_hz = 120;  // telemetry on the stick grid for an exact check
  Simulation sim(c);
  TimeHistory h;
  sim.run(1, &h);
  // Frames at multiples of 4 stick samples; theta_D there = theta 3 frames
  // (12 samples) earlier.
  for (std::size_t k = 12; k < h.t.size(); k += 4) ASSERT_NEAR(h.theta_D[k], h.theta[k - 12], 1e-14) << k;
}

LoopConfig closed_loop() {
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.pilot.kind = PilotKind::neal_smith;
  c.pilot.gain = 1.0;
  c.pilot.lead_s = 0.3;
  c.pilot.delay_s = 0.25;
  c.task = load_named_task("mil1797a-1a");
  c.duration_s = 10;
  c.turbulence.kind = TurbulenceKind::von_karman_5_1;
  c.turbulence.sigma_w_m_s = 0.5;
  c.gust.peak_m_s = 1.2192;
  c.gust.start_s = 3;
  c.plant.noise_theta_rad = 0.001;
  c.delays.additional_s = 0.1;
  return c;
}

TEST(Engine, SameSeedBitIdenticalWithAndWithoutThreads) {
  std::vector<PointSpec> pts;
  for (int p = 0; p < 3; ++p) {
    PointSpec ps;
    ps.point_id = static_cast<std::uint64_t>(p);
    ps.config = closed_loop();
    ps.config.delays.additional_s = 0.033 * p;
    pts.push_back(ps);
  }
  const auto a = run_points(pts, 5, 99, 1);
  const auto b = run_points(pts, 5, 99, 2);
  const auto c = run_points(pts, 5, 100, 2);
  for (std::size_t p = 0; p < pts.size(); ++p)
    for (std::size_t r = 0; r < 5; ++r) {
      EXPECT_EQ(a[p].runs[r].metrics.rmste_rad, b[p].runs[r].metrics.rmste_rad);
      EXPECT_EQ(a[p].runs[r].metrics.rmsde_rad, b[p].runs[r].metrics.rmsde_rad);
      EXPECT_NE(a[p].runs[r].metrics.rmste_rad, c[p].runs[r].metrics.rmste_rad);
    }
  // Runs differ from each other (independent streams).
  EXPECT_NE(a[0].runs[0].metrics.rmste_rad, a[0].runs[1].metrics.rmste_rad);
}

TEST(Engine, RunsDoNotDependOnPreviousRuns) {
  Simulation sim(closed_loop());
  const double first = sim.run(5).metrics.rmste_rad;
  sim.run(6);
  EXPECT_EQ(sim.run(5).metrics.rmste_rad, first);
}

TEST(Engine, ElevatorLimitAndDeadband) {
  LoopConfig c = open_loop_step(0.5 * 0.25 / 20.0);  // half the dead zone
  c.plant.deadband = true;
  TimeHistory h;
  Simulation(c).run(1, &h);
  EXPECT_EQ(h.theta.back(), 0.0);
  EXPECT_EQ(h.elevator.back(), 0.0);
  LoopConfig big = open_loop_step(2.0);  // 40 deg command, limit 20 deg
  big.plant.limits = true;
  Simulation(big).run(1, &h);
  EXPECT_NEAR(h.elevator.back(), -20 * kDeg, 1e-12);
}

TEST(Engine, BadConfigNamesField) {
  LoopConfig c = closed_loop();
  c.rates.display_hz = 0;
  try {
    Simulation s(c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rates.display_hz");
  }
}

}  // namespace
}  // namespace reckon::sim
