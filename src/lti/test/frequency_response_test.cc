#include "lti/frequency_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/analysis.h"
#include "lti/pade.h"
#include "lti/transfer_function.h"
#include "lti_test_util.h"

namespace reckon::lti {
namespace {
using test::M;
constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(FrequencyResponse, FirstOrderLagClosedForm) {
  const StateSpace g = test::lag(2.0);
  const Bode b = bode(g, {0.1, 1.0, 2.0, 20.0, 2000.0});
  for (std::size_t k = 0; k < b.w_rad_s.size(); ++k) {
    const double w = b.w_rad_s[k];
    EXPECT_NEAR(b.mag_db[k], -10 * std::log10(1 + w * w / 4), 1e-12);
    EXPECT_NEAR(b.phase_deg[k], -std::atan(w / 2) * kDeg, 1e-10);
  }
}

TEST(FrequencyResponse, PureDelayHasUnitGainAndExactLinearPhase) {
  // A static unit gain through 0.5 s: no wrapping however large w tau gets.
  const StateSpace g(Matrix::Zero(0, 0), Matrix::Zero(0, 1), Matrix::Zero(1, 0), M({{1}}), 0.5);
  const Bode b = bode(g, {1.0, 10.0, 100.0, 1000.0}, 0.25);
  for (std::size_t k = 0; k < b.w_rad_s.size(); ++k) {
    EXPECT_NEAR(b.mag_db[k], 0, 1e-12);
    EXPECT_NEAR(b.phase_deg[k], -b.w_rad_s[k] * 0.75 * kDeg, 1e-9);
  }
}

TEST(FrequencyResponse, PhaseIsContinuousForDoubleIntegratorAndNonMinimumPhase) {
  // 1/s^2 stays at -180 (or +180) on every grid point: never a 360 jump.
  const StateSpace dbl(M({{0, 1}, {0, 0}}), M({{0}, {1}}), M({{1, 0}}), M({{0}}));
  const Bode b = bode(dbl, {0.01, 0.1, 1, 10});
  for (double p : b.phase_deg) EXPECT_NEAR(std::abs(p), 180.0, 1e-9);
  // (1 - s)/(1 + s): phase -2 atan(w), continuous from 0 to -180.
  const StateSpace allpass = to_state_space({(Vector(2) << -1, 1).finished(), (Vector(2) << 1, 1).finished(), 0});
  std::vector<double> w;
  for (int k = 0; k <= 60; ++k) w.push_back(std::pow(10.0, -3 + 0.1 * k));
  const Bode a = bode(allpass, w);
  for (std::size_t k = 0; k < w.size(); ++k) EXPECT_NEAR(a.phase_deg[k], -2 * std::atan(w[k]) * kDeg, 1e-8);
  // Lightly damped pair: the phase passes -90 at w_n and heads to -180.
  const StateSpace res(M({{0, 1}, {-100, -0.2}}), M({{0}, {100}}), M({{1, 0}}), M({{0}}));
  const Bode r = bode(res, {1, 9.99, 10, 10.01, 100});
  EXPECT_NEAR(r.phase_deg[2], -90, 1e-9);
  EXPECT_LT(r.phase_deg[4], -179);
  EXPECT_GT(r.phase_deg[0], -1);
}

TEST(FrequencyResponse, RejectsBadFrequencies) {
  const StateSpace g = test::lag(1.0);
  EXPECT_THROW(bode(g, {1.0, 0.5}), InputError);
  EXPECT_THROW(bode(g, {-1.0}), InputError);
  EXPECT_THROW(bode(g, {1.0}, -0.1), InputError);
}

TEST(Pade, PhaseErrorShrinksWithOrderAndGainIsUnity) {
  const double tau = 0.2;
  double previous_error = 1e9;
  for (int order = 1; order <= 6; ++order) {
    const StateSpace p = to_state_space(pade(tau, order));
    // All-pass at every frequency.
    for (double w : {0.5, 5.0, 50.0}) EXPECT_NEAR(std::abs(freq_response(p, w)), 1.0, 1e-9);
    // Phase error at w tau = 2 decreases monotonically with order.
    const double w = 2.0 / tau;
    const double err = std::abs(bode(p, {w}).phase_deg[0] + w * tau * kDeg);
    EXPECT_LT(err, previous_error);
    previous_error = err;
  }
  // First order: phase is exactly -2 atan(w tau / 2) (eq. 2.10).
  const StateSpace p1 = to_state_space(pade(tau, 1));
  for (double w : {1.0, 10.0, 30.0}) EXPECT_NEAR(bode(p1, {w}).phase_deg[0], -2 * std::atan(w * tau / 2) * kDeg, 1e-9);
  EXPECT_LT(previous_error, 1e-3);
  EXPECT_THROW(pade(-0.1, 2), InputError);
  EXPECT_THROW(pade(0.1, 0), InputError);
}

TEST(Margins, ThirdOrderLoopClosedForm) {
  // L = K / (s (s+1)^2): phase crossover at w = 1 where |L| = K/2.
  const StateSpace l = to_state_space({(Vector(1) << 1).finished(), (Vector(4) << 1, 2, 1, 0).finished(), 0});
  const Margins m = margins(l);
  ASSERT_TRUE(m.gain_margin_db && m.phase_crossover_rad_s);
  EXPECT_NEAR(*m.phase_crossover_rad_s, 1.0, 1e-9);
  EXPECT_NEAR(*m.gain_margin_db, 20 * std::log10(2.0), 1e-9);
  // Gain crossover where w (1 + w^2) = 1: w = 0.6823278.
  ASSERT_TRUE(m.gain_crossover_rad_s && m.phase_margin_deg);
  const double wc = *m.gain_crossover_rad_s;
  EXPECT_NEAR(wc * (1 + wc * wc), 1.0, 1e-9);
  EXPECT_NEAR(*m.phase_margin_deg, 180 - 90 - 2 * std::atan(wc) * kDeg, 1e-7);
  // A delay removes phase margin by w_c tau exactly.
  const Margins md = margins(l, 0.1);
  EXPECT_NEAR(*md.phase_margin_deg, *m.phase_margin_deg - wc * 0.1 * kDeg, 1e-7);
}

TEST(Margins, TwoDelayedPathsClosedForm) {
  // L = (1/s)(0.5 e^{-0.1 s} + 0.5 e^{-0.3 s}) = e^{-0.2 s} cos(0.1 w) / s on
  // the jw axis: |L| = cos(0.1 w) / w, phase -90 deg - 0.2 w (w < 5 pi).
  // Phase crossover at 0.2 w = pi/2; gain crossover where cos(0.1 w) = w.
  const StateSpace half_integrator = to_state_space({(Vector(1) << 0.5).finished(), (Vector(2) << 1, 0).finished(), 0});
  const DelayedSystem l(std::vector<DelayedTerm>{{half_integrator, 0.1}, {half_integrator, 0.3}});
  const Margins m = margins(l, 1e-2, 10.0);
  ASSERT_TRUE(m.phase_crossover_rad_s && m.gain_margin_db);
  const double wp = std::numbers::pi / 2 / 0.2;
  EXPECT_NEAR(*m.phase_crossover_rad_s, wp, 1e-9 * wp);
  EXPECT_NEAR(*m.gain_margin_db, -20 * std::log10(std::cos(0.1 * wp) / wp), 1e-9);
  double wc = 1.0;  // Newton on cos(0.1 w) - w
  for (int k = 0; k < 50; ++k) wc -= (std::cos(0.1 * wc) - wc) / (-0.1 * std::sin(0.1 * wc) - 1);
  ASSERT_TRUE(m.gain_crossover_rad_s && m.phase_margin_deg);
  EXPECT_NEAR(*m.gain_crossover_rad_s, wc, 1e-9);
  EXPECT_NEAR(*m.phase_margin_deg, 90 - 0.2 * wc * kDeg, 1e-7);
  // One path: the StateSpace form is the same routine on one term.
  const StateSpace integrator = to_state_space({(Vector(1) << 1).finished(), (Vector(2) << 1, 0).finished(), 0});
  const Margins one = margins(DelayedSystem(integrator, 0.2), 1e-2, 10.0), same = margins(integrator, 0.2, 1e-2, 10.0);
  ASSERT_TRUE(one.phase_margin_deg && same.phase_margin_deg);
  EXPECT_EQ(*one.phase_margin_deg, *same.phase_margin_deg);
  EXPECT_NEAR(*one.phase_margin_deg, 90 - 0.2 * kDeg, 1e-7);  // crossover at w = 1
}

TEST(Analysis, PolesZerosDamping) {
  // (s + 3) / (s^2 + 2 s + 4): omega_n = 2, zeta = 0.5, zero at -3.
  const StateSpace g = to_state_space({(Vector(2) << 1, 3).finished(), (Vector(3) << 1, 2, 4).finished(), 0});
  const auto modes = damp(g);
  ASSERT_EQ(modes.size(), 2u);
  for (const auto& m : modes) {
    EXPECT_NEAR(m.omega_n_rad_s, 2.0, 1e-12);
    EXPECT_NEAR(m.zeta, 0.5, 1e-12);
  }
  const auto z = zeros(g);
  ASSERT_EQ(z.size(), 1);
  EXPECT_NEAR(z(0).real(), -3.0, 1e-10);
  EXPECT_NEAR(z(0).imag(), 0.0, 1e-10);
}

}  // namespace
}  // namespace reckon::lti
