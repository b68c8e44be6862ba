#include "hq/ocm.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Ocm, BadInput) {
  EXPECT_THROW(ocm(test::delayed({1}, {1, -1}, 0.1)), InputError);
  OcmOptions o;
  o.neuromuscular_lag_s = 0;
  EXPECT_THROW(ocm(test::delayed({1}, {1, 0}), o), InputError);
}

}  // namespace
}  // namespace reckon::hq
