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

// The pilot roll-off (NealSmithOptions::stability_pole_rad_s, thesis 3.2.2)
// enters only the stability check and caps the resonance search. On strictly
// proper plants, whose loops roll off by themselves, it must change nothing:
// every catalogue aircraft at 0, 0.1 and 0.2 s gives the same pilot, resonance
// and Level with the roll-off and without.
TEST(NealSmith, RollOffChangesNothingOnStrictlyProperPlants) {
  int graded = 0;
  for (const char* name : {"f8-dfbw-landing", "f8-dfbw-formation", "utility-uav", "vra-105", "vra-86", "vra-75"}) {
    const lti::StateSpace plant = airframe::load_catalogue_aircraft(name).pilot_model();
    for (double d : {0.0, 0.1, 0.2}) {
      NealSmithOptions with, without;
      without.stability_pole_rad_s = 0.0;
      const NealSmithResult a = neal_smith(lti::DelayedSystem(plant, d), with);
      const NealSmithResult b = neal_smith(lti::DelayedSystem(plant, d), without);
      ASSERT_EQ(a.resonance_db.has_value(), b.resonance_db.has_value()) << name << " " << d;
      if (!a.resonance_db) continue;
      ++graded;
      EXPECT_EQ(*a.resonance_db, *b.resonance_db) << name << " " << d;
      EXPECT_EQ(*a.pilot_gain, *b.pilot_gain) << name << " " << d;
      EXPECT_EQ(a.level, b.level) << name << " " << d;
      EXPECT_LT(*a.resonance_rad_s, 20.0) << name << " " << d;
    }
  }
  EXPECT_GE(graded, 12);
}

// A loop with direct feedthrough (the state predictor's D = C Phi B of eq.
// 3.9): the pure-lead pilot's gain grows without bound, so without the
// roll-off no pilot is stable; with the thesis's 20 rad/s pole the criterion
// grades it, and a small feedthrough (which changes the plant a little at
// omega_BW) leaves the result near that of the plant without it. VRA 105 at
// 3.5 rad/s, D = 0.005: measured resonance -0.26 vs 0.05 dB; 0.1 s of delay
// moves it by 5.4 dB, so 0.5 dB still separates "graded as the plant" from a
// delay-sized change.
TEST(NealSmith, FeedthroughNeedsThePilotRollOff) {
  const lti::StateSpace plant = airframe::load_catalogue_aircraft("vra-105").pilot_model();
  const lti::StateSpace d(lti::Matrix::Zero(0, 0), lti::Matrix::Zero(0, 1), lti::Matrix::Zero(1, 0),
                          lti::Matrix::Constant(1, 1, 0.005));
  const lti::DelayedSystem with_d({{plant, 0.0}, {d, 0.0}});
  NealSmithOptions pure;
  pure.stability_pole_rad_s = 0.0;
  const NealSmithResult strict = neal_smith(with_d, pure);
  EXPECT_FALSE(strict.resonance_db);
  ASSERT_FALSE(strict.reasons.empty());
  EXPECT_EQ(strict.reasons.front().second, "every pilot meeting the bandwidth and droop rules destabilises the loop");
  const NealSmithResult graded = neal_smith(with_d);
  const NealSmithResult plain = neal_smith(lti::DelayedSystem(plant));
  ASSERT_TRUE(graded.resonance_db && plain.resonance_db);
  EXPECT_EQ(graded.stability_pole_rad_s, 20.0);
  EXPECT_NEAR(*graded.resonance_db, *plain.resonance_db, 0.5);
  EXPECT_NEAR(*graded.compensation_deg, *plain.compensation_deg, 1.0);
}

TEST(NealSmith, BadInput) {
  EXPECT_THROW(parse_neal_smith_variant("modern"), InputError);
  NealSmithOptions o;
  o.bandwidth_rad_s = -1.0;
  EXPECT_THROW(neal_smith(test::delayed({1}, {1, 1, 0}), o), InputError);
  EXPECT_THROW(neal_smith(test::delayed({1}, {1, -2, 1}, 0.1)), InputError);
  for (double p : {-1.0, std::nan("")}) {
    NealSmithOptions bad;
    bad.stability_pole_rad_s = p;
    EXPECT_THROW(neal_smith(test::delayed({1}, {1, 1, 0}), bad), InputError) << p;
  }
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

namespace reckon::hq {
namespace {

// The 2 dB relaxation (docs/hq.md): where the droop rule leaves a resonance
// below 2 dB, the relaxed pilot sits on the -90 deg contour at omega_BW
// with a resonance of exactly 2 dB and a droop no worse than -3 dB; where it
// is already at or above 2 dB nothing changes. At least one catalogue case
// must be relaxed, so the rule is exercised.
TEST(NealSmithRelaxation, ResonanceRaisedToTwoDbWithLessDroop) {
  int relaxed = 0;
  for (const std::string& name : airframe::catalogue_names()) {
    const lti::StateSpace plant = airframe::load_catalogue_aircraft(name).pilot_model();
    for (Category c : {Category::A, Category::C}) {
      NealSmithOptions o;
      o.category = c;
      const lti::DelayedSystem sys(plant, 0.0);
      const NealSmithResult plain = neal_smith(sys, o);
      o.relax_2db = true;
      const NealSmithResult r = neal_smith(sys, o);
      if (!plain.resonance_db) continue;
      if (*plain.resonance_db >= 2.0 || !r.relaxed_2db) {
        EXPECT_FALSE(*plain.resonance_db >= 2.0 && r.relaxed_2db) << name;
        EXPECT_EQ(*r.resonance_db, *plain.resonance_db) << name;
        EXPECT_EQ(*r.droop_db, *plain.droop_db) << name;
        continue;
      }
      ++relaxed;
      EXPECT_NEAR(*r.resonance_db, 2.0, 1e-6) << name;
      EXPECT_GE(*r.droop_db, -3.0 - 1e-9) << name;
      EXPECT_GT(*r.droop_db, *plain.droop_db) << name;  // the pilot traded droop for resonance
      const double w = r.bandwidth_rad_s;
      const cd l = *r.pilot_gain * cd(1, w * *r.lead_s) / cd(1, w * *r.lag_s) * std::exp(cd(0, -w * 0.3)) * sys.response(w);
      EXPECT_NEAR(std::arg(l / (1.0 + l)) * kDeg, -90.0, 1e-8) << name;
      EXPECT_FALSE(plain.relaxed_2db);
    }
  }
  EXPECT_GT(relaxed, 0);
}

}  // namespace
}  // namespace reckon::hq
