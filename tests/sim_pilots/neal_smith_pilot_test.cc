// "The pilot the Neal-Smith analysis finds" as the simulation flies it
// (studies/sim_pilots.cc): its linear face is hq's pilot times the fast
// pole of thesis 3.2.2, it is chosen for the loop the pilot sees (total
// delay, compensator), and the simulated loop is stable and tracks.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "hq/neal_smith.h"
#include "lti/analysis.h"
#include "lti/connect.h"
#include "lti/frequency_response.h"
#include "sim/engine.h"
#include "sim/experiment.h"
#include "studies/sim_pilots.h"

namespace reckon::sim {
namespace {

using cd = std::complex<double>;
constexpr double kDeg = std::numbers::pi / 180.0;

LoopConfig uav_loop(double additional_s) {
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.delays.uplink_s = 0.150;
  c.delays.downlink_s = 0.033;
  c.delays.additional_s = additional_s;
  c.delays.mode = AdditionalDelayMode::interpolated;
  c.task = smoothed_step_task(10 * kDeg, 3.5, 1.0, 15.0);
  c.pilot.kind = PilotKind::neal_smith;
  c.pilot.fast_pole_rad_s = 20.0;
  return c;
}

PilotSpec analysed(const LoopConfig& c) {
  PilotRequest rq;
  rq.kind = PilotRequestKind::neal_smith_analysis;
  return studies::resolve_sim_pilot(rq, c);
}

double report(const PilotSpec& p, const std::string& key) {
  for (const auto& [k, v] : p.report)
    if (k == key) return v;
  ADD_FAILURE() << "no " << key;
  return NAN;
}

TEST(NealSmithPilot, LinearFaceIsHqPilotTimesFastPole) {
  const LoopConfig c = uav_loop(0.1);
  const PilotSpec p = analysed(c);
  // hq directly on the same loop: theta per stick with 183 + 100 ms.
  lti::StateSpace plant = c.aircraft.pilot_model();
  plant.set_delay_s(0.183);
  const hq::NealSmithResult r = hq::neal_smith(lti::DelayedSystem(plant, 0.1));
  ASSERT_TRUE(r.pilot_gain && r.lead_s);
  EXPECT_FALSE(r.integrator_added);
  std::printf("Neal-Smith pilot at 283 ms: K %.6g stick/rad, lead %.4g s, lag %.4g s, delay %.3g s; GM %.2f dB, PM %.1f deg at %.2f rad/s\n",
              p.gain, p.lead_s, p.lag_s, p.delay_s, report(p, "gain_margin_db"), report(p, "phase_margin_deg"),
              report(p, "crossover_rad_s"));
  const Pilot pilot(p, 1.0 / 120);
  for (double w : {0.3, 1.0, 2.0, 3.5, 8.0}) {
    const cd s(0, w);
    const cd hq_pilot = *r.pilot_gain * std::exp(-s * r.pilot_delay_s) * (*r.lead_s * s + 1.0) / (r.lag_s.value_or(0) * s + 1.0);
    const cd expected = hq_pilot * 20.0 / (s + 20.0);
    const cd ours = lti::freq_response(pilot.linear(), w);
    EXPECT_LT(std::abs(ours - expected), 1e-12 * std::abs(expected)) << "w " << w;
  }
}

TEST(NealSmithPilot, MarginsAgreeWithLtiMargins) {
  // The pilot's reported margins (lti::margins of the pilot-vehicle
  // DelayedSystem built by pilot_vehicle_loop) against lti::margins of the
  // same loop written as one delayed rational transfer function.
  const LoopConfig c = uav_loop(0.1);
  const PilotSpec p = analysed(c);
  lti::StateSpace yp = lti::to_state_space(pilot_transfer_function(p, nullptr));
  yp.set_delay_s(0.0);
  lti::StateSpace yc = c.aircraft.pilot_model();
  yc.set_delay_s(0.0);
  const lti::Margins m = lti::margins(lti::series(yp, yc), p.delay_s + 0.283, 1e-2, 1e2);
  ASSERT_TRUE(m.gain_margin_db && m.phase_margin_deg);
  EXPECT_NEAR(report(p, "gain_margin_db"), *m.gain_margin_db, 1e-9);
  EXPECT_NEAR(report(p, "phase_margin_deg"), *m.phase_margin_deg, 1e-7);
  EXPECT_NEAR(report(p, "crossover_rad_s"), *m.gain_crossover_rad_s, 1e-9 * *m.gain_crossover_rad_s);
}

TEST(NealSmithPilot, SimulatedLoopIsStableAndTracksSmoothedStep) {
  LoopConfig c = uav_loop(0.0);
  c.pilot = analysed(c);
  ASSERT_GT(report(c.pilot, "gain_margin_db"), 0.0);
  // Linear loop (no dead zone): type 1 (theta/stick has a free s), so the
  // error dies out; the last 3 s of the 15 s run sit at the 10 deg command.
  c.plant.deadband = false;
  {
    Simulation sim(c);
    TimeHistory h;
    const RunResult r = sim.run(1, &h);
    EXPECT_FALSE(r.metrics.diverged);
    EXPECT_FALSE(r.metrics.pio);
    double worst = 0;
    for (std::size_t k = h.t.size() - 360; k < h.t.size(); ++k) worst = std::max(worst, std::abs(h.theta[k] - 10 * kDeg));
    std::printf("Neal-Smith pilot, 183 ms, no dead zone: |theta - 10 deg| <= %.4f deg over the last 3 s\n", worst / kDeg);
    EXPECT_LT(worst, 0.05 * kDeg);
  }
  // With the dead zone the loop stops where the pilot's stick no longer
  // leaves it: |K_G K_p e| <= dead zone, e = theta_T - theta (steady, no lead).
  c.plant.deadband = true;
  {
    Simulation sim(c);
    TimeHistory h;
    const RunResult r = sim.run(1, &h);
    EXPECT_FALSE(r.metrics.diverged);
    const double e_end = 10 * kDeg - h.theta.back();
    const double bound = c.aircraft.elevator_deadband_rad / (c.aircraft.stick_gain * c.pilot.gain);
    std::printf("with the dead zone: standing error %.4f deg, bound %.4f deg\n", e_end / kDeg, bound / kDeg);
    EXPECT_LE(std::abs(e_end), bound * (1 + 1e-6));
    EXPECT_GT(std::abs(e_end), 0.0);  // the dead zone is there
  }
}

TEST(NealSmithPilot, ChosenForTheLoopThePilotSees) {
  // More delay: a different pilot, hq's for that delay.
  const PilotSpec p0 = analysed(uav_loop(0.0));
  const PilotSpec p1 = analysed(uav_loop(0.1));
  lti::StateSpace plant = uav_loop(0).aircraft.pilot_model();
  plant.set_delay_s(0.183);
  const hq::NealSmithResult r1 = hq::neal_smith(lti::DelayedSystem(plant, 0.1));
  EXPECT_NEAR(p1.gain, *r1.pilot_gain, 1e-12 * *r1.pilot_gain);
  EXPECT_GT(std::abs(p1.lead_s - p0.lead_s), 1e-3);
  // At 483 ms no Neal-Smith pilot exists: an error naming the field.
  try {
    analysed(uav_loop(0.3));
    ADD_FAILURE() << "expected no pilot at 483 ms";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pilot.from");
  }
  // A compensator: the analysis reads its pilot_view (a Crane lead/lag here:
  // hq finds no Neal-Smith pilot for this aircraft's predictor loops).
  LoopConfig c = uav_loop(0.1);
  c.compensator = make_compensator_hook("leadlag:method=crane,wc=3.5,delay=0.1", c.aircraft, {});
  ASSERT_TRUE(c.compensator.pilot_view);
  const PilotSpec pc = analysed(c);
  const hq::NealSmithResult rc = hq::neal_smith(c.compensator.pilot_view(plant, 0.1));
  ASSERT_TRUE(rc.pilot_gain);
  EXPECT_NEAR(pc.gain, *rc.pilot_gain, 1e-12 * *rc.pilot_gain);
  EXPECT_NEAR(pc.lead_s, *rc.lead_s, 1e-12);
  EXPECT_GT(std::abs(pc.gain - p1.gain), 1e-3 * p1.gain);
  std::printf("compensated (Crane lead/lag) at 283 ms: K %.4g, lead %.4g s, GM %.2f dB, PM %.1f deg\n", pc.gain,
              pc.lead_s, report(pc, "gain_margin_db"), report(pc, "phase_margin_deg"));
}

}  // namespace
}  // namespace reckon::sim
