#include "hq/ocm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "test_models.h"

namespace reckon::hq {
namespace {

// The control-rate weight is chosen so the neuromuscular lag is tau_N, the
// noise iteration converges, and the eq. 2.20 rating follows from J.
TEST(Ocm, NeuromuscularLagAndHqrDefinition) {
  const lti::StateSpace plant = airframe::load_catalogue_aircraft("vra-105").pilot_model();
  const OcmResult r = ocm(lti::DelayedSystem(plant, 0.0));
  EXPECT_NEAR(r.neuromuscular_lag_s, 0.1, 1e-6);
  EXPECT_GT(r.iterations, 1);
  EXPECT_GT(r.cost_J, 0.0);
  EXPECT_LT(r.rms_error, 1.0);  // better than not tracking at all (sigma_c = 1)
  EXPECT_NEAR(r.hqr, 5.5 + 3.7 * std::log10(r.cost_J / 1.0), 1e-12);  // omega_w = 1 rad/s
  ASSERT_TRUE(r.crossover_rad_s);
  EXPECT_GT(*r.phase_margin_deg, 0.0);
}

// K/s: the classic OCM result is a pilot-vehicle crossover of a few rad/s
// with a phase margin that leaves the loop stable.
TEST(Ocm, IntegratorPlantCrossesOverStably) {
  const OcmResult r = ocm(test::delayed({1.0}, {1, 0}));
  ASSERT_TRUE(r.crossover_rad_s);
  EXPECT_GT(*r.crossover_rad_s, 1.0);
  EXPECT_LT(*r.crossover_rad_s, 10.0);
  EXPECT_GT(*r.phase_margin_deg, 20.0);
}

// Thesis 3.1.1, Fig. 3.1: with added delay the optimal pilot lowers its
// crossover ("crossover regression") and the error grows.
TEST(Ocm, CrossoverRegressesAndCostGrowsWithDelay) {
  const lti::StateSpace plant = airframe::load_catalogue_aircraft("vra-105").pilot_model();
  double last_wc = 1e9, last_j = 0;
  for (double d : {0.0, 0.1, 0.2, 0.3, 0.4}) {
    const OcmResult r = ocm(lti::DelayedSystem(plant, d));
    ASSERT_TRUE(r.crossover_rad_s) << d;
    EXPECT_LT(*r.crossover_rad_s, last_wc) << "delay " << d;
    EXPECT_GT(r.cost_J, last_j) << "delay " << d;
    last_wc = *r.crossover_rad_s;
    last_j = r.cost_J;
  }
}

// The OCM works on a minimal realisation of the controlled element, so a
// realisation with extra modes the stick cannot reach or the display does
// not show gives the same pilot. The split one, G/2 + G/2 with every mode
// (the free integrator too) duplicated, is the shape of the alpha-q Kalman
// predictor's pilot view; on it the LQ Riccati equation had no stabilising
// solution.
TEST(Ocm, NonMinimalRealisationGivesTheMinimalResult) {
  const lti::StateSpace g = airframe::load_catalogue_aircraft("vra-105").pilot_model();
  const auto n = g.n_states();
  auto grown = [&](const lti::Matrix& a_new, const lti::Matrix& b_new, const lti::Matrix& c_new) {
    const auto k = a_new.rows();
    lti::Matrix A = lti::Matrix::Zero(n + k, n + k), B(n + k, 1), C(1, n + k);
    A.topLeftCorner(n, n) = g.A();
    A.bottomRightCorner(k, k) = a_new;
    B << g.B(), b_new;
    C << g.C(), c_new;
    return lti::StateSpace(A, B, C, g.D());
  };
  const lti::Matrix one = lti::Matrix::Constant(1, 1, 1.0), zero = lti::Matrix::Zero(1, 1);
  const lti::StateSpace uncontrollable = grown(-2.0 * one, zero, 0.7 * one);
  const lti::StateSpace unobservable = grown(-0.5 * one, one, zero);
  const lti::StateSpace split = grown(g.A(), g.B(), 0.5 * g.C());  // G + G/2, halved below
  lti::Matrix half = split.C();
  half.leftCols(n) *= 0.5;
  const lti::StateSpace split_half(split.A(), split.B(), half, split.D());
  for (double d : {0.0, 0.2}) {
    const OcmResult want = ocm(lti::DelayedSystem(g, d));
    for (const auto& [label, sys] : {std::pair{"uncontrollable", uncontrollable}, std::pair{"unobservable", unobservable},
                                    std::pair{"split", split_half}}) {
      SCOPED_TRACE(std::string(label) + " delay " + std::to_string(d));
      OcmResult r;
      ASSERT_NO_THROW(r = ocm(lti::DelayedSystem(sys, d)));
      EXPECT_EQ(r.iterations, want.iterations);
      // Round-off in another state basis, carried through a noise iteration
      // stopped at a 1e-6 relative step: agreement to about 1e-8.
      EXPECT_NEAR(r.cost_J, want.cost_J, 1e-7 * want.cost_J);
      EXPECT_NEAR(r.rms_error, want.rms_error, 1e-7 * want.rms_error);
      EXPECT_NEAR(r.rms_control, want.rms_control, 1e-7 * want.rms_control);
      EXPECT_NEAR(r.control_rate_weight, want.control_rate_weight, 1e-7 * want.control_rate_weight);
      ASSERT_TRUE(r.crossover_rad_s);
      EXPECT_NEAR(*r.crossover_rad_s, *want.crossover_rad_s, 1e-6);
      EXPECT_NEAR(*r.phase_margin_deg, *want.phase_margin_deg, 1e-5);
      EXPECT_NEAR(*r.bacon_schmidt_resonance_db, *want.bacon_schmidt_resonance_db, 1e-6);
    }
  }
}

// ocm_pilot() solves once and reads both its matrices and its criterion
// numbers from that solution: they are ocm()'s to the last bit, and the
// regulator satisfies the Kalman filter's stability and the lag it was
// designed for.
TEST(Ocm, PilotCarriesTheSameSolutionAsTheCriterion) {
  const lti::DelayedSystem sys(airframe::load_catalogue_aircraft("utility-uav").pilot_model(), 0.1);
  const OcmPilot p = ocm_pilot(sys);
  const OcmResult r = ocm(sys);
  EXPECT_EQ(p.result.cost_J, r.cost_J);
  EXPECT_EQ(p.result.iterations, r.iterations);
  ASSERT_TRUE(p.result.crossover_rad_s && r.crossover_rad_s);
  EXPECT_EQ(*p.result.crossover_rad_s, *r.crossover_rad_s);
  const lti::KalmanPredictorRegulator& k = p.regulator;
  EXPECT_EQ(k.delay_s, OcmOptions{}.observation_delay_s);
  EXPECT_NEAR(1.0 / k.neuromuscular_rate_rad_s, r.neuromuscular_lag_s, 1e-15);
  EXPECT_EQ(k.u_index, k.A.rows() - 1);
  EXPECT_LT((k.A - k.L * k.C_y).eigenvalues().real().maxCoeff(), 0.0);
}

TEST(Ocm, BadInput) {
  EXPECT_THROW(ocm(test::delayed({1}, {1, -1}, 0.1)), InputError);
  OcmOptions o;
  o.neuromuscular_lag_s = 0;
  EXPECT_THROW(ocm(test::delayed({1}, {1, 0}), o), InputError);
}

// The plant's delay enters the internal model as a Pade all-pass, so
// |G_e(jw)| and with it L_u = (1/pi) int ln(1 + |G_e|^2 / g) dw (Bode's
// integral of the LQ loop) do not depend on it: g is the same at every delay.
// The F-8's near-cheap-control LQ problem is the sensitive one (g ~ 1e-7):
// Brent's search on SB02OD's gains scattered g by 1e-8 across delays; the
// Newton search on Newton-Kleinman-refined solutions holds it to 1e-10.
TEST(Ocm, ControlRateWeightDoesNotDependOnThePlantDelay) {
  for (const char* name : {"f8-dfbw-landing", "vra-105", "utility-uav"}) {
    const lti::StateSpace plant = airframe::load_catalogue_aircraft(name).pilot_model();
    const double g0 = ocm(lti::DelayedSystem(plant, 0.0)).control_rate_weight;
    for (double d : {0.1, 0.25, 0.4}) {
      const OcmResult r = ocm(lti::DelayedSystem(plant, d));
      EXPECT_NEAR(r.control_rate_weight, g0, 1e-10 * g0) << name << " " << d;
      EXPECT_NEAR(r.neuromuscular_lag_s, 0.1, 1e-12) << name << " " << d;
    }
  }
}

}  // namespace
}  // namespace reckon::hq
