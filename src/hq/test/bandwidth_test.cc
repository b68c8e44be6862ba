#include "hq/bandwidth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "hq/bandwidth_levels.h"
#include "test_models.h"

namespace reckon::hq {
namespace {

using test::delayed;
constexpr double kPi = std::numbers::pi;

// K/s e^{-s tau}: phase -90 deg - w tau, so omega_180 = pi/(2 tau), the phase
// bandwidth pi/(4 tau), the gain bandwidth omega_180/2 = pi/(4 tau) too, and
// tau_p = (270 - 180)/(57.3 * 2 omega_180) = tau/2. The gain bandwidth is
// where the gain is 6 dB (a factor 10^(6/20), not 2) above that at omega_180.
TEST(Bandwidth, IntegratorWithDelayClosedForm) {
  for (double tau : {0.05, 0.183, 0.4, 1.3}) {
    const BandwidthResult r = bandwidth(delayed({2.5}, {1, 0}, tau));
    ASSERT_TRUE(r.omega_180_rad_s);
    EXPECT_NEAR(*r.omega_180_rad_s, kPi / (2 * tau), 1e-10 * kPi / (2 * tau));
    EXPECT_NEAR(*r.omega_bw_phase_rad_s, kPi / (4 * tau), 1e-10 * kPi / (4 * tau));
    const double w_gain = kPi / (2 * tau) / std::pow(10.0, 6.0 / 20.0);
    EXPECT_NEAR(*r.omega_bw_gain_rad_s, w_gain, 1e-10 * w_gain);
    EXPECT_NEAR(*r.tau_p_s, tau / 2, 1e-10);
    EXPECT_NEAR(*r.omega_bw_rad_s, kPi / (4 * tau), 1e-10 * kPi / (4 * tau));
    EXPECT_EQ(*r.limited_by, BandwidthLimit::phase);  // pi/(4 tau) < w_gain by 0.2 %
  }
}

// A pure gain with delay: phase -w tau, omega_180 = pi/tau, tau_p = tau/2; the
// gain is flat, so there is no gain bandwidth and omega_BW = 3 pi/(4 tau).
TEST(Bandwidth, PureGainWithDelay) {
  const double tau = 0.2;
  const BandwidthResult r = bandwidth(delayed({3.0}, {1}, tau));
  EXPECT_NEAR(*r.omega_180_rad_s, kPi / tau, 1e-9);
  EXPECT_NEAR(*r.tau_p_s, tau / 2, 1e-10);
  EXPECT_FALSE(r.omega_bw_gain_rad_s);
  EXPECT_NEAR(*r.omega_bw_phase_rad_s, 3 * kPi / (4 * tau), 1e-9);
  EXPECT_EQ(*r.limited_by, BandwidthLimit::phase);
}

// 1/(s(s+1)) never reaches -180 deg: phase bandwidth where atan(w) = 45 deg.
TEST(Bandwidth, PhaseNeverReaches180) {
  const BandwidthResult r = bandwidth(delayed({1}, {1, 1, 0}));
  EXPECT_FALSE(r.omega_180_rad_s);
  EXPECT_FALSE(r.tau_p_s);
  EXPECT_FALSE(r.level);
  ASSERT_TRUE(r.omega_bw_phase_rad_s);
  EXPECT_NEAR(*r.omega_bw_phase_rad_s, 1.0, 1e-10);
  EXPECT_EQ(*r.omega_bw_rad_s, *r.omega_bw_phase_rad_s);
  EXPECT_FALSE(r.reasons.empty());
}

// A free integrator alone never reaches -135 deg: nothing is defined, and
// every empty field says why.
TEST(Bandwidth, IntegratorWithoutDelayHasNoBandwidth) {
  const BandwidthResult r = bandwidth(delayed({1}, {1, 0}));
  EXPECT_FALSE(r.omega_bw_rad_s);
  EXPECT_FALSE(r.omega_180_rad_s);
  EXPECT_GE(r.reasons.size(), 4u);
}

// Second-order lag K w^2/(s^2 + 2 zeta w s + w^2) e^{-s tau}: omega_180 from
// the exact equation atan2(2 zeta w0 w, w0^2 - w^2) + w tau = pi.
TEST(Bandwidth, SecondOrderWithDelayMatchesPhaseEquation) {
  const double w0 = 4.0, z = 0.5, tau = 0.1;
  const BandwidthResult r = bandwidth(delayed({w0 * w0}, {1, 2 * z * w0, w0 * w0}, tau));
  const double w = *r.omega_180_rad_s;
  EXPECT_NEAR(std::atan2(2 * z * w0 * w, w0 * w0 - w * w) + w * tau, kPi, 1e-11);
  const double wp = *r.omega_bw_phase_rad_s;
  EXPECT_NEAR(std::atan2(2 * z * w0 * wp, w0 * w0 - wp * wp) + wp * tau, 0.75 * kPi, 1e-11);
  auto mag = [&](double x) { return w0 * w0 / std::hypot(w0 * w0 - x * x, 2 * z * w0 * x); };
  EXPECT_NEAR(mag(*r.omega_bw_gain_rad_s), std::pow(10.0, 6.0 / 20.0) * mag(w), 1e-10 * mag(w));
}

// A plant without free integrator, with several -135 deg crossings: a lag
// dip then recovery (lead) before the delay takes the phase down for good.
TEST(Bandwidth, SeveralPhaseCrossingsUseTheLastBelowOmega180) {
  // (s/0.5+1)^2/((s/0.05+1)^2 (s/20+1)) e^{-0.05 s}: phase dips below -135 near 0.16 rad/s, recovers.
  const lti::DelayedSystem sys =
      delayed({4.0, 4.0, 1.0}, {400.0 / 20.0, 400.0 + 40.0 / 20.0, 40.0 + 1.0 / 20.0, 1.0}, 0.05);
  const BandwidthResult r = bandwidth(sys);
  ASSERT_TRUE(r.omega_bw_phase_rad_s);
  ASSERT_TRUE(r.omega_180_rad_s);
  EXPECT_GT(*r.omega_bw_phase_rad_s, 1.0);
  EXPECT_LT(*r.omega_bw_phase_rad_s, *r.omega_180_rad_s);
}

TEST(Bandwidth, UnstablePlantIsAnInputError) {
  EXPECT_THROW(bandwidth(delayed({1}, {1, -1}, 0.1)), InputError);
}

// Thesis 3.1.2: with added delay the bandwidth regresses and tau_p grows.
TEST(Bandwidth, CatalogueTrendsWithDelay) {
  for (const char* name : {"utility-uav", "f8-dfbw-landing", "vra-105"}) {
    const lti::StateSpace plant = airframe::load_catalogue_aircraft(name).pilot_model();
    double last_bw = 1e9, last_tau = -1;
    for (double d : {0.02, 0.05, 0.1, 0.2, 0.3, 0.4}) {
      const BandwidthResult r = bandwidth(lti::DelayedSystem(plant, d));
      ASSERT_TRUE(r.omega_bw_rad_s) << name;
      ASSERT_TRUE(r.tau_p_s) << name;
      EXPECT_LT(*r.omega_bw_rad_s, last_bw) << name << " delay " << d;
      EXPECT_GT(*r.tau_p_s, last_tau) << name << " delay " << d;
      last_bw = *r.omega_bw_rad_s;
      last_tau = *r.tau_p_s;
    }
  }
}

TEST(BandwidthLevels, CategoryABoundaries) {
  EXPECT_EQ(bandwidth_level(Category::A, 7.0, 0.01), 1);
  EXPECT_EQ(bandwidth_level(Category::A, 7.0, 0.05), 2);  // needs 7.6 at 0.05 s
  EXPECT_EQ(bandwidth_level(Category::A, 7.7, 0.05), 1);
  EXPECT_EQ(bandwidth_level(Category::A, 2.0, 0.12), 2);
  EXPECT_EQ(bandwidth_level(Category::A, 1.5, 0.12), 3);  // needs 1.76
  EXPECT_EQ(bandwidth_level(Category::A, 20.0, 0.2), 3);  // above the Level 2 ceiling
  EXPECT_EQ(bandwidth_level(Category::B, 1.5, 0.12), 3);
  EXPECT_EQ(bandwidth_level(Category::C, 3.0, 0.1), 1);
  EXPECT_EQ(bandwidth_level(Category::C, 2.0, 0.1), 2);
  EXPECT_EQ(bandwidth_level(Category::C, 2.0, 0.2), 3);
}

TEST(BandwidthLevels, UnknownCategoryIsAnInputError) {
  EXPECT_THROW(parse_category("D"), InputError);
  EXPECT_EQ(parse_category("c"), Category::C);
}

}  // namespace
}  // namespace reckon::hq

namespace reckon::hq {
namespace {

// A compensated loop is a sum of delayed paths (thesis eq. 3.9). A perfect
// predictor shows the pilot G + G e^{-s d} - G e^{-s d} = G: every criterion
// must then read the undelayed plant, through response() alone.
TEST(Bandwidth, SumOfDelayedPathsIsAnalysedLikeItsSum) {
  const lti::StateSpace g = test::tf({4.0}, {1, 2.8, 4.0, 0});
  lti::StateSpace minus_g = g;
  minus_g = lti::StateSpace(g.A(), g.B(), -g.C(), -g.D());
  const lti::DelayedSystem perfect(std::vector<lti::DelayedTerm>{{g, 0.1}, {g, 0.3}, {minus_g, 0.3}});
  const lti::DelayedSystem plain(g, 0.1);
  const BandwidthResult a = bandwidth(perfect), b = bandwidth(plain);
  ASSERT_TRUE(a.omega_bw_rad_s && b.omega_bw_rad_s && a.tau_p_s && b.tau_p_s);
  EXPECT_NEAR(*a.omega_180_rad_s, *b.omega_180_rad_s, 1e-9 * *b.omega_180_rad_s);
  EXPECT_NEAR(*a.omega_bw_rad_s, *b.omega_bw_rad_s, 1e-9 * *b.omega_bw_rad_s);
  EXPECT_NEAR(*a.tau_p_s, *b.tau_p_s, 1e-9);
}

}  // namespace
}  // namespace reckon::hq

namespace reckon::hq {
namespace {

// Issue 15 item 2: no -180 deg crossing (no delay), so tau_p and the Level
// are undefined; level_at_zero_tau_p is the chart's Level at tau_p = 0 for
// omega_BW = omega_BW_phase. K/(s(s/a + 1)) has its -135 deg point at a.
TEST(BandwidthLevelAtZeroTauP, DelayFreeRateResponse) {
  struct Case {
    double a;
    Category c;
    int level;
  };
  // Cat A: Level 1 from 6.5 rad/s, Level 2 from 1.0 (criteria.md 1.3);
  // Cat C: 2.5 and 1.5 rad/s.
  for (const Case& k : {Case{8.0, Category::A, 1}, Case{2.0, Category::A, 2}, Case{0.5, Category::A, 3},
                        Case{3.0, Category::C, 1}, Case{2.0, Category::C, 2}, Case{1.0, Category::C, 3}}) {
    BandwidthOptions o;
    o.category = k.c;
    const BandwidthResult r = bandwidth(delayed({k.a}, {1, k.a, 0}, 0.0), o);
    EXPECT_FALSE(r.omega_180_rad_s);
    EXPECT_FALSE(r.tau_p_s);
    EXPECT_FALSE(r.level);
    ASSERT_TRUE(r.omega_bw_rad_s);
    EXPECT_NEAR(*r.omega_bw_rad_s, k.a, 1e-10 * k.a);
    ASSERT_TRUE(r.level_at_zero_tau_p) << k.a;
    EXPECT_EQ(*r.level_at_zero_tau_p, k.level) << k.a;
  }
  // With a delay the ordinary Level applies and the tau_p = 0 one is empty.
  const BandwidthResult d = bandwidth(delayed({8.0}, {1, 8.0, 0}, 0.1));
  EXPECT_TRUE(d.level);
  EXPECT_FALSE(d.level_at_zero_tau_p);
}

// Every catalogue aircraft and mode states a Level at zero added delay,
// in both categories: measured, or at tau_p = 0 when tau_p is undefined.
TEST(BandwidthLevelAtZeroTauP, EveryCatalogueAircraftHasALevel) {
  for (const std::string& name : airframe::catalogue_names()) {
    const airframe::Aircraft a = airframe::load_catalogue_aircraft(name);
    for (const std::string& mode : a.modes.empty() ? std::vector<std::string>{""} : a.mode_names()) {
      const airframe::Aircraft m = mode.empty() ? a : a.with_mode(mode);
      for (Category c : {Category::A, Category::C}) {
        BandwidthOptions o;
        o.category = c;
        const BandwidthResult r = bandwidth(lti::DelayedSystem(m.pilot_model()), o);
        EXPECT_TRUE(r.level || r.level_at_zero_tau_p) << name << ":" << mode;
        EXPECT_FALSE(r.level && r.level_at_zero_tau_p) << name << ":" << mode;
        if (r.level_at_zero_tau_p) {
          EXPECT_EQ(*r.level_at_zero_tau_p, bandwidth_level(c, *r.omega_bw_rad_s, 0.0)) << name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace reckon::hq
