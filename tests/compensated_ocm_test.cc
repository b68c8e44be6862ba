// The OCM pilot (hq::ocm, hq::ocm_pilot) on the loops a compensated pilot
// sees: every compensate pilot view (the Section 5.5 Kalman predictor
// variants, the state, observer and velocity predictors, lead/lag), built as
// `reckon hq ocm --compensator SPEC --delay T` builds them
// (studies/hq_loop.cc: parse_compensator_spec(...)->pilot_view(plant, T)).
// Links hq and compensate, which may not include each other (DESIGN.md), so
// it lives here.
//
// These views are sums of delayed paths sharing poles (the alpha-q variant
// integrates predicted q into theta beside the plant's own integrator; the
// Kalman filter's modes appear in two paths) and carry a fast filter pole
// (about -280 rad/s for alpha-q-theta-kalman); before the OCM took a minimal
// realisation of its internal model and subdivided its Van Loan covariance
// integral, alpha-q failed in the LQ Riccati equation and
// alpha-q-theta-kalman with an indefinite observation-noise covariance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "airframe/catalogue.h"
#include "compensate/spec.h"
#include "hq/ocm.h"

namespace rc = reckon::compensate;
namespace hq = reckon::hq;
namespace lti = reckon::lti;
namespace af = reckon::airframe;

namespace {

lti::DelayedSystem view(const af::Aircraft& ac, const std::string& spec, double delay_s) {
  const lti::StateSpace plant = ac.pilot_model();
  rc::SpecContext ctx;
  ctx.plant = plant;
  ctx.aircraft = ac;
  return rc::parse_compensator_spec(spec, ctx)->pilot_view(plant, delay_s);
}

std::vector<std::string> specs(double delay_s) {
  const std::string d = "delay=" + std::to_string(delay_s);
  return {"kalman:measure=theta," + d,         "kalman:measure=alpha-q," + d,
          "kalman:measure=alpha-q-theta," + d, "kalman:measure=alpha-q-theta-kalman," + d,
          "predictor:" + d,                    "predictor:" + d + ",predict=q",
          "observer:" + d,                     "velocity:" + d,
          "leadlag:" + d,                      "predictor:" + d + "+washout:tau=1"};
}

// Every view solves, the control-rate weight still gives tau_N, and the
// optimal pilot does better with the compensator than with the delay alone
// (J below the uncompensated delayed plant's, a stable crossover).
TEST(CompensatedOcm, SolvesOnEveryCompensatorView) {
  for (const char* name : {"utility-uav", "vra-105"}) {
    const af::Aircraft ac = af::load_catalogue_aircraft(name);
    for (double d : {0.1, 0.2}) {
      const hq::OcmResult unc = hq::ocm(lti::DelayedSystem(ac.pilot_model(), d));
      for (const std::string& s : specs(d)) {
        SCOPED_TRACE(std::string(name) + " +" + std::to_string(d) + " s " + s);
        hq::OcmResult r;
        ASSERT_NO_THROW(r = hq::ocm(view(ac, s, d)));
        EXPECT_NEAR(r.neuromuscular_lag_s, 0.1, 1e-6);
        EXPECT_GT(r.iterations, 1);
        EXPECT_TRUE(std::isfinite(r.cost_J));
        EXPECT_GT(r.cost_J, 0.05);
        EXPECT_LT(r.cost_J, unc.cost_J);
        EXPECT_GT(r.rms_error, 0.1);
        EXPECT_LT(r.rms_error, 1.0);
        EXPECT_TRUE(std::isfinite(r.hqr));
        ASSERT_TRUE(r.crossover_rad_s);
        EXPECT_GT(*r.crossover_rad_s, 1.0);
        EXPECT_LT(*r.crossover_rad_s, 6.0);
        EXPECT_GT(*r.phase_margin_deg, 30.0);
      }
    }
  }
}

// The Kalman predictors' linear pilot views are transfer-function equal to
// the state predictor's (the filter is transparent without noise): theta,
// alpha-q-theta and alpha-q-theta-kalman to predictor:delay=T, alpha-q (which
// predicts q and integrates it) to predictor:delay=T,predict=q. Their state
// spaces differ (19 states against 3 for the UAV's alpha-q-theta-kalman view),
// so the OCM on a minimal realisation must give the same pilot.
TEST(CompensatedOcm, KalmanVariantsMatchTheStatePredictor) {
  for (const char* name : {"utility-uav", "vra-105"}) {
    const af::Aircraft ac = af::load_catalogue_aircraft(name);
    for (double d : {0.1, 0.2}) {
      const std::string t = "delay=" + std::to_string(d);
      const hq::OcmResult theta = hq::ocm(view(ac, "predictor:" + t, d));
      const hq::OcmResult q = hq::ocm(view(ac, "predictor:" + t + ",predict=q", d));
      for (const char* m : {"theta", "alpha-q-theta", "alpha-q-theta-kalman", "alpha-q"}) {
        SCOPED_TRACE(std::string(name) + " +" + std::to_string(d) + " s " + m);
        const hq::OcmResult& want = std::string(m) == "alpha-q" ? q : theta;
        const hq::OcmResult r = hq::ocm(view(ac, std::string("kalman:measure=") + m + "," + t, d));
        EXPECT_NEAR(r.cost_J, want.cost_J, 1e-5 * want.cost_J);
        EXPECT_NEAR(r.rms_error, want.rms_error, 1e-5 * want.rms_error);
        EXPECT_NEAR(*r.crossover_rad_s, *want.crossover_rad_s, 1e-4);
        EXPECT_NEAR(*r.phase_margin_deg, *want.phase_margin_deg, 1e-3);
      }
    }
  }
}

// The simulation's pilot (sim's `ocm`, studies/sim_pilots.cc) on the
// view that failed: consistent matrices, a stable filter and loop.
TEST(CompensatedOcm, PilotMatricesOnTheKalmanView) {
  const af::Aircraft ac = af::load_catalogue_aircraft("utility-uav");
  const hq::OcmPilot pilot = hq::ocm_pilot(view(ac, "kalman:measure=alpha-q-theta-kalman,delay=0.1", 0.1));
  const lti::KalmanPredictorRegulator& p = pilot.regulator;
  const auto n = p.A.rows();
  ASSERT_EQ(p.B.rows(), n);
  ASSERT_EQ(p.C_y.rows(), 2);
  ASSERT_EQ(p.C_y.cols(), n);
  ASSERT_EQ(p.L.rows(), n);
  ASSERT_EQ(p.K.cols(), n);
  EXPECT_EQ(p.u_index, n - 1);
  EXPECT_NEAR(p.neuromuscular_rate_rad_s, 10.0, 1e-5);
  EXPECT_LT((p.A - p.L * p.C_y).eigenvalues().real().maxCoeff(), 0.0);
  lti::Matrix Acl = p.A - p.B * p.K;
  EXPECT_LT(Acl.eigenvalues().real().maxCoeff(), 0.0);
  EXPECT_GT(p.observation_noise[0], 0.0);
  EXPECT_GT(p.observation_noise[1], 0.0);
  EXPECT_GT(p.motor_noise, 0.0);
  EXPECT_NEAR(pilot.result.cost_J, hq::ocm(view(ac, "predictor:delay=0.1", 0.1)).cost_J, 1e-5 * pilot.result.cost_J);
}

}  // namespace
