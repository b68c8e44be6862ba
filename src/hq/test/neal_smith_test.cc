#include "hq/neal_smith.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "hq/neal_smith_levels.h"
#include "test_models.h"

namespace reckon::hq {
namespace {

using cd = std::complex<double>;
constexpr double kDeg = 180.0 / std::numbers::pi;

// criteria.md 2.3: the lead/lag puts exactly phi at omega_BW, and for lag its
// phase extremum sits at omega_BW (tau_p1 tau_p2 omega_BW^2 = 1).
TEST(NealSmith, LeadLagClosedForm) {
  for (double w : {1.5, 2.5, 3.5}) {
    for (double phi : {-60.0, -20.0, 0.0, 15.0, 70.0}) {
      const auto [t1, t2] = neal_smith_lead_lag(phi, w);
      EXPECT_NEAR(std::arg(cd(1, w * t1) / cd(1, w * t2)) * kDeg, phi, 1e-10);
      if (phi < 0) EXPECT_NEAR(t1 * t2 * w * w, 1.0, 1e-12);
      else EXPECT_EQ(t2, 0.0);
    }
  }
}

// On the solution the closed loop has phase -90 deg at omega_BW and the droop
// is -3 dB; the pilot model is stable and the loop damped.
TEST(NealSmith, SolutionMeetsTheRules) {
  const lti::StateSpace plant = airframe::load_catalogue_aircraft("f8-dfbw-landing").pilot_model();
  NealSmithOptions o;
  o.category = Category::C;
  const NealSmithResult r = neal_smith(lti::DelayedSystem(plant, 0.06), o);
  ASSERT_TRUE(r.pilot_gain) << (r.reasons.empty() ? "" : r.reasons[0].second);
  EXPECT_DOUBLE_EQ(r.bandwidth_rad_s, 2.5);
  EXPECT_NEAR(*r.droop_db, -3.0, 1e-6);
  const double w = 2.5;
  const cd p = lti::DelayedSystem(plant, 0.06).response(w);
  const cd l = *r.pilot_gain * cd(1, w * *r.lead_s) / cd(1, w * *r.lag_s) * std::exp(cd(0, -w * 0.3)) * p;
  EXPECT_NEAR(std::arg(l / (1.0 + l)) * kDeg, -90.0, 1e-8);
  EXPECT_GT(*r.closed_loop_damping, 0.0);
  EXPECT_GT(*r.resonance_db, 0.0);
}

// Thesis 3.1.2 (Fig. 3.4): with delay the closed-loop resonance and the pilot
// lead both grow.
TEST(NealSmith, ResonanceAndLeadGrowWithDelay) {
  for (const char* name : {"f8-dfbw-landing", "vra-75"}) {
    const lti::StateSpace plant = airframe::load_catalogue_aircraft(name).pilot_model();
    NealSmithOptions o;
    o.category = Category::C;
    double last_res = -1e9, last_comp = -1e9;
    for (double d : {0.0, 0.1, 0.2, 0.3}) {
      const NealSmithResult r = neal_smith(lti::DelayedSystem(plant, d), o);
      ASSERT_TRUE(r.resonance_db) << name << " " << d;
      EXPECT_GT(*r.resonance_db, last_res) << name << " delay " << d;
      EXPECT_GT(*r.compensation_deg, last_comp) << name << " delay " << d;
      last_res = *r.resonance_db;
      last_comp = *r.compensation_deg;
    }
  }
}

// MIL-STD-1797A: 0.25 s pilot delay, and (5s+1)/s only for a plant with no
// free integrator.
TEST(NealSmith, MilStdVariantAddsIntegratorOnlyWithoutFreeS) {
  NealSmithOptions o;
  o.variant = NealSmithVariant::milstd;
  const NealSmithResult rate = neal_smith(test::delayed({4.0}, {1, 2.8, 4.0, 0}, 0.1), o);
  EXPECT_FALSE(rate.integrator_added);
  EXPECT_DOUBLE_EQ(rate.pilot_delay_s, 0.25);
  const NealSmithResult att = neal_smith(test::delayed({4.0}, {1, 2.8, 4.0}, 0.1), o);
  EXPECT_TRUE(att.integrator_added);
  EXPECT_TRUE(att.droop_db);
}

TEST(NealSmith, BadInput) {
  EXPECT_THROW(parse_neal_smith_variant("modern"), InputError);
  NealSmithOptions o;
  o.bandwidth_rad_s = -1.0;
  EXPECT_THROW(neal_smith(test::delayed({1}, {1, 1, 0}), o), InputError);
  EXPECT_THROW(neal_smith(test::delayed({1}, {1, -2, 1}, 0.1)), InputError);
}

TEST(NealSmithLevels, ChartRegions) {
  const auto& old = neal_smith_boundaries_old();
  EXPECT_EQ(neal_smith_level(old, 0.0, 2.0), 1);
  EXPECT_EQ(neal_smith_level(old, 0.0, 4.0), 2);
  EXPECT_EQ(neal_smith_level(old, 0.0, 12.0), 3);
  EXPECT_EQ(neal_smith_level(old, 60.0, 0.0), 2);   // Level 1/2 line is at -6.1 dB there
  EXPECT_EQ(neal_smith_level(old, -40.0, 0.0), 2);  // more lag than the Level 1 region allows
  const auto& nw = neal_smith_boundaries_new();
  EXPECT_EQ(neal_smith_level(nw, 30.0, 3.0), 1);
  EXPECT_EQ(neal_smith_level(nw, 30.0, 8.0), 2);  // Level 2/3 line at 8.81 dB at 30 deg
  EXPECT_EQ(neal_smith_level(nw, 30.0, 9.0), 3);
}

}  // namespace
}  // namespace reckon::hq
