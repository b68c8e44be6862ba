#include "lti/delayed_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/time_response.h"
#include "lti_test_util.h"

namespace reckon::lti {
namespace {
using test::M;
constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(DelayedSystem, SingleTermIsTheExactBode) {
  const DelayedSystem d(test::lag(2.0), 0.3);
  const Bode b = d.bode({0.5, 5, 50});
  for (std::size_t k = 0; k < 3; ++k) {
    const double w = b.w_rad_s[k];
    EXPECT_NEAR(b.phase_deg[k], (-std::atan(w / 2) - 0.3 * w) * kDeg, 1e-9);
  }
}

TEST(DelayedSystem, TwoPathsTrackPhaseAcrossManyTurns) {
  // 1/(s+1) (e^{-0.2 s} + 0.5 e^{-0.7 s}): the sum's phase, tracked from low
  // frequency, must agree with the principal value everywhere and keep
  // falling on average like -w * (weighted) delay, with no 360 jumps.
  std::vector<DelayedTerm> terms = {{test::lag(1.0), 0.2}, {StateSpace(M({{-1}}), M({{0.5}}), M({{1}}), M({{0}})), 0.7}};
  const DelayedSystem d(terms);
  std::vector<double> w;
  for (int k = 0; k <= 400; ++k) w.push_back(std::pow(10.0, -2 + 4.0 * k / 400));
  const Bode b = d.bode(w);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const auto g = 1.0 / std::complex<double>(1, w[k]) * (std::polar(1.0, -0.2 * w[k]) + 0.5 * std::polar(1.0, -0.7 * w[k]));
    EXPECT_NEAR(b.mag_db[k], 20 * std::log10(std::abs(g)), 1e-9);
    const double diff = std::remainder(b.phase_deg[k] - std::arg(g) * kDeg, 360.0);
    EXPECT_NEAR(diff, 0.0, 1e-7);
  }
  // The dominant path is the 0.2 s one, so at high frequency the phase sits
  // within 90 deg of -90 - 0.2 w (in degrees): the tracking counted every turn.
  EXPECT_NEAR(b.phase_deg.back(), -90 - 0.2 * w.back() * kDeg, 90.0);
}

TEST(DelayedSystem, PadeStateSpaceMatchesAtLowFrequencyAndStepInTime) {
  std::vector<DelayedTerm> terms = {{test::lag(1.0), 0.1}, {test::lag(3.0), 0.0}};
  const DelayedSystem d(terms);
  const StateSpace p = d.pade_state_space(6);
  for (double w : {0.1, 1.0, 3.0}) EXPECT_NEAR(std::abs(freq_response(p, w) - d.response(w)), 0.0, 1e-6);
  // The step of the sum is the sum of the shifted steps.
  const Matrix y = step_response(p, {0.5, 1.0, 2.0});
  for (int k = 0; k < 3; ++k) {
    const double t = std::vector<double>{0.5, 1.0, 2.0}[k];
    EXPECT_NEAR(y(0, k), (1 - std::exp(-(t - 0.1))) + (1 - std::exp(-3 * t)), 2e-3);
  }
  EXPECT_TRUE(d.is_stable());
  EXPECT_EQ(DelayedSystem(test::integrator()).integrators(), 1);
  EXPECT_THROW(d.with_extra_delay(-1.0), InputError);
}

// The free integrators of the sum, whichever path holds them: a Kalman
// predictor's view has its plant integrator in a later path, paths can
// duplicate one, and equal integrators behind different delays cancel.
TEST(DelayedSystem, IntegratorsAreTheSumsNotTheFirstPaths) {
  const StateSpace s1 = test::integrator();
  const StateSpace minus_s1(M({{0}}), M({{1}}), M({{-1}}), M({{0}}));
  const StateSpace dbl(M({{0, 1}, {0, 0}}), M({{0}, {1}}), M({{1, 0}}), M({{0}}));  // 1/s^2
  const StateSpace minus_dbl(M({{0, 1}, {0, 0}}), M({{0}, {1}}), M({{-1, 0}}), M({{0}}));
  EXPECT_EQ(DelayedSystem({{test::lag(1.0), 0.0}, {s1, 0.1}}).integrators(), 1);  // in the second path
  EXPECT_EQ(DelayedSystem({{s1, 0.1}, {test::lag(2.0), 0.0}}).integrators(), 1);
  EXPECT_EQ(DelayedSystem({{s1, 0.0}, {s1, 0.2}}).integrators(), 1);              // 2/s at low frequency
  EXPECT_EQ(DelayedSystem({{s1, 0.1}, {minus_s1, 0.3}}).integrators(), 0);         // (e^-0.1s - e^-0.3s)/s -> 0.2
  EXPECT_EQ(DelayedSystem({{test::lag(3.0), 0.0}, {dbl, 0.05}}).integrators(), 2);
  EXPECT_EQ(DelayedSystem({{dbl, 0.0}, {minus_dbl, 0.0}, {s1, 0.1}}).integrators(), 1);
  // The count is the order of the low-frequency asymptote |G| ~ c / w^k.
  const DelayedSystem cancel({{s1, 0.1}, {minus_s1, 0.3}});
  EXPECT_NEAR(std::abs(cancel.response(1e-4)), 0.2, 1e-6);
}

}  // namespace
}  // namespace reckon::lti
