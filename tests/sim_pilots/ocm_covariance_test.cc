// The OCM pilot flown in the simulation on the OCM's own task against hq's
// covariance prediction (issue 5 item 3): the strongest check that the
// time-domain pilot (filter, predictor, gains, remnant) is the pilot hq
// analyses. The Monte Carlo statistics carry their own standard error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "airframe/catalogue.h"
#include "hq/ocm.h"
#include "sim/engine.h"
#include "sim/experiment.h"
#include "sim/monte_carlo.h"
#include "studies/sim_pilots.h"

namespace reckon::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A clean loop the OCM describes: no nonlinearity, no noise but the pilot's,
// display and telemetry at the stick rate, the whole plant delay `delay_s`
// between stick and elevator.
LoopConfig ocm_loop(int rate_hz, double delay_s, double sigma_rad, double omega_w) {
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.plant.deadband = false;
  c.plant.limits = false;
  c.rates = {rate_hz, rate_hz, rate_hz, rate_hz};
  c.delays.uplink_s = delay_s;
  c.delays.downlink_s = 0.0;
  c.delays.additional_s = 0.0;
  c.delays.mode = AdditionalDelayMode::interpolated;
  c.task = ocm_forcing_task(sigma_rad, omega_w, 130.0);
  c.pilot.kind = PilotKind::ocm;
  c.pilot.stick_limit = 1e6;  // the OCM is linear
  c.pilot.command_rms_rad = sigma_rad;
  c.pilot.rate_window_s = 1.0 / rate_hz;
  PilotRequest rq;
  rq.kind = PilotRequestKind::ocm;
  rq.forcing_bandwidth_rad_s = omega_w;
  c.pilot = studies::resolve_sim_pilot(rq, c);
  return c;
}

struct Stats {
  double rms_e = 0, se_rms_e = 0, rms_u = 0, se_rms_u = 0;
};

// RMS error (theta_T - theta shown) and stick after a 30 s transient, pooled
// over runs; standard errors from the spread of the per-run mean squares.
Stats fly(const LoopConfig& c, int runs) {
  Simulation sim(c);
  const int skip = 30 * c.rates.stick_hz;
  std::vector<double> me, mu;
  TimeHistory h;
  for (int r = 0; r < runs; ++r) {
    sim.run(derive_seed(11, 0, static_cast<std::uint64_t>(r)), &h);
    double se = 0, su = 0;
    int n = 0;
    for (std::size_t k = static_cast<std::size_t>(skip); k < h.t.size(); ++k, ++n) {
      const double e = h.theta_T[k] - h.theta_shown[k];
      se += e * e;
      su += h.stick[k] * h.stick[k];
    }
    me.push_back(se / n);
    mu.push_back(su / n);
  }
  auto pooled = [&](const std::vector<double>& v, double& rms, double& se_rms) {
    double m = 0, s2 = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) s2 += (x - m) * (x - m);
    const double se_ms = std::sqrt(s2 / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
    rms = std::sqrt(m);
    se_rms = se_ms / (2 * rms);  // delta method
  };
  Stats s;
  pooled(me, s.rms_e, s.se_rms_e);
  pooled(mu, s.rms_u, s.se_rms_u);
  return s;
}

double report(const PilotSpec& p, const char* key) {
  for (const auto& [k, v] : p.report)
    if (k == key) return v;
  ADD_FAILURE() << "no " << key;
  return NAN;
}

void compare(int rate_hz, double delay_s, int runs, double allowance) {
  const double sigma = 1.0 * kDeg, ww = 1.0;
  const LoopConfig c = ocm_loop(rate_hz, delay_s, sigma, ww);
  const double pred_e = report(c.pilot, "predicted_rms_error_deg") * kDeg;
  const double pred_u = report(c.pilot, "predicted_rms_stick");
  const Stats s = fly(c, runs);
  std::printf("OCM %d Hz, plant delay %.3f s, %d runs x 100 s: rms e %.5f +/- %.5f deg (hq %.5f), rms stick %.5f +/- %.5f (hq %.5f)\n",
              rate_hz, delay_s, runs, s.rms_e / kDeg, s.se_rms_e / kDeg, pred_e / kDeg, s.rms_u, s.se_rms_u, pred_u);
  // 3 standard errors of the Monte Carlo estimate plus the stated
  // discretisation allowance (relative).
  EXPECT_NEAR(s.rms_e, pred_e, 3 * s.se_rms_e + allowance * pred_e);
  EXPECT_NEAR(s.rms_u, pred_u, 3 * s.se_rms_u + allowance * pred_u);
}

// Measured convergence (64 runs x 100 s each, rms e sim/hq - 1): 60 Hz
// +7.6 %, 120 Hz +3.3 %, 240 Hz +1.2 %, 480 Hz +0.8 %, 960 Hz +0.7 % (SE
// 0.6 %): a first-order discretisation bias (the held stick and the
// backward-difference rate each add about dt/2 of delay the continuous OCM
// does not have), gone at fine steps. So the agreement is asserted at
// 480 Hz with 3 SE plus 1 %, and the 120 Hz bias of the station's rate
// is asserted to be positive and below 5 % (docs/sim.md).
TEST(OcmCovariance, SimulationMatchesPredictionAt480Hz) { compare(480, 0.0, 48, 0.01); }

// The plant's 183 ms in the loop: hq's pilot models it by a Pade
// approximant (order 2), the simulation delays exactly.
TEST(OcmCovariance, SimulationMatchesPredictionWithBaselineDelay) { compare(480, 0.183, 48, 0.01); }

TEST(OcmCovariance, StickRateBiasIsSmallAndPositive) {
  const double sigma = 1.0 * kDeg;
  const LoopConfig c = ocm_loop(120, 0.183, sigma, 1.0);
  const double pred_e = report(c.pilot, "predicted_rms_error_deg") * kDeg;
  const Stats s = fly(c, 48);
  std::printf("OCM 120 Hz, 183 ms: rms e %.5f +/- %.5f deg, hq %.5f (%+.2f %%)\n", s.rms_e / kDeg, s.se_rms_e / kDeg,
              pred_e / kDeg, 100 * (s.rms_e / pred_e - 1));
  EXPECT_GT(s.rms_e, pred_e - 3 * s.se_rms_e);
  EXPECT_LT(s.rms_e, 1.05 * pred_e + 3 * s.se_rms_e);
}

}  // namespace
}  // namespace reckon::sim
