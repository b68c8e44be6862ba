// Issue 16 class 2 for the criteria: degenerate models are refused before
// any solver runs, and huge delays end quickly with a result or a
// NumericalError, never an unbounded walk. Each test also bounds the time.
#include <gtest/gtest.h>

#include <chrono>
#include <complex>
#include <cmath>
#include <numbers>
#include <optional>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "hq/bandwidth.h"
#include "hq/factored_response.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"
#include "hq/response_walk.h"
#include "lti/analysis.h"
#include "lti/frequency_response.h"
#include "test_models.h"

namespace reckon::hq {
namespace {

using lti::Matrix;

// Wall time of f() in seconds.
template <class F>
double seconds(F f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

lti::DelayedSystem zero_gain() {  // C = 0: stable, but the response is identically zero
  Matrix A(2, 2), B(2, 1), C = Matrix::Zero(1, 2);
  A << -1, 0, 0, -2;
  B << 1, 1;
  return lti::DelayedSystem(lti::StateSpace(A, B, C, Matrix::Zero(1, 1)));
}

lti::DelayedSystem all_zero() {
  return lti::DelayedSystem(lti::StateSpace(Matrix::Zero(2, 2), Matrix::Zero(2, 1), Matrix::Zero(1, 2), Matrix::Zero(1, 1)));
}

// B reaches only a mode that C does not see: every C A^k B is zero.
lti::DelayedSystem unobservable() {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << -1, 0, 0, -3;
  B << 1, 0;
  C << 0, 1;
  return lti::DelayedSystem(lti::StateSpace(A, B, C, Matrix::Zero(1, 1)));
}

TEST(Bounded, ZeroGainModelIsRefusedByEveryCriterion) {
  for (const auto& sys : {zero_gain(), all_zero(), unobservable()}) {
    const double t = seconds([&] {
      EXPECT_THROW(bandwidth(sys), InputError);
      EXPECT_THROW(BandwidthSweep{sys}, InputError);
      EXPECT_THROW(neal_smith(sys), InputError);
      EXPECT_THROW(ocm(sys), InputError);
    });
    EXPECT_LT(t, 1.0);
  }
  // A non-zero response is not refused: 1e-200 gain is small, not zero.
  EXPECT_FALSE(lti::identically_zero(test::tf({1e-200}, {1, 1})));
  EXPECT_TRUE(lti::identically_zero(unobservable().terms()[0].sys));
}

TEST(Bounded, ZerosOfAllZeroModelReturnNone) {
  // Eigen's RealQZ never returned on this pencil; the channel is D = 0.
  lti::StateSpace s(Matrix::Zero(3, 3), Matrix::Zero(3, 1), Matrix::Zero(1, 3), Matrix::Zero(1, 1));
  EXPECT_LT(seconds([&] { EXPECT_EQ(lti::zeros(s).size(), 0); }), 1.0);
}

// 1e6 s of delay: the phase at the lowest analysed frequency is already
// -1e3 rad, so the Bandwidth criterion's omega_180 is undefined (with its
// reason), at once, and the sweep answers the same.
TEST(Bounded, BandwidthWithHugeDelayAnswersAtOnce) {
  const lti::StateSpace p = airframe::load_catalogue_aircraft("vra-105").pilot_model();
  BandwidthResult r;
  const double t = seconds([&] { r = bandwidth(lti::DelayedSystem(p, 1e6)); });
  EXPECT_LT(t, 1.0);
  EXPECT_FALSE(r.omega_180_rad_s);
  EXPECT_FALSE(r.omega_bw_phase_rad_s);
  EXPECT_FALSE(r.level);
  ASSERT_FALSE(r.reasons.empty());
  EXPECT_EQ(r.reasons.front().first, "omega_180_rad_s");
  const BandwidthResult s = BandwidthSweep(lti::DelayedSystem(p)).at(1e6);
  EXPECT_FALSE(s.omega_180_rad_s);
}

TEST(Bounded, NealSmithAndOcmWithHugeDelayReturn) {
  const lti::DelayedSystem sys(airframe::load_catalogue_aircraft("vra-105").pilot_model(), 1e6);
  double t = seconds([&] {
    try {
      const NealSmithResult r = neal_smith(sys);
      // No pilot can meet the rules through 1e6 s of delay; every field is
      // empty with a reason.
      EXPECT_FALSE(r.level);
      EXPECT_FALSE(r.reasons.empty());
    } catch (const NumericalError&) {
    }
  });
  EXPECT_LT(t, 2.0);
  t = seconds([&] { EXPECT_THROW(ocm(sys), NumericalError); });
  EXPECT_LT(t, 2.0);
}

// A walk the guards cannot advance ends in a NumericalError after
// kMaxSteps, with bounded memory (forget_between), not an endless loop.
TEST(Bounded, ResponseWalkHasAStepCap) {
  const double tau = 1e6;
  ResponseWalk walk([tau](double w) { return std::polar(1.0, -w * tau); }, 1e-3, -1e-3 * tau * 180 / std::numbers::pi, tau);
  const double t = seconds([&] {
    EXPECT_THROW(
        {
          for (;;) {
            walk.step();
            if (walk.steps() % 4096 == 0) walk.forget_between();
          }
        },
        NumericalError);
  });
  EXPECT_EQ(walk.steps(), ResponseWalk::kMaxSteps + 1);
  EXPECT_LT(t, 2.0);
  // A response that stops being finite ends the walk at once.
  ResponseWalk bad([](double w) { return w < 2e-3 ? std::complex<double>(1.0, 0.0) : std::complex<double>(NAN, 0.0); },
                   1e-3, 0.0, 0.0);
  EXPECT_THROW(bad.extend_to(1.0), NumericalError);
}

TEST(Bounded, MarginsWithHugeDelayEndInNumericalError) {
  const lti::StateSpace p = test::tf({2.0}, {1, 2, 1});
  EXPECT_LT(seconds([&] { EXPECT_THROW(lti::margins(p, 1e308), NumericalError); }), 1.0);
  // 1 s is resolved as before: the phase crossover of 2/(s+1)^2 e^{-s}.
  const lti::Margins m = lti::margins(p, 1.0);
  ASSERT_TRUE(m.phase_crossover_rad_s);
  const double w = *m.phase_crossover_rad_s;
  EXPECT_NEAR(-2 * std::atan(w) - w, -std::numbers::pi, 1e-9);
}

// The sweep's crossings at each delay, checked on lti::bode of the delayed
// plant (its own phase continuation from poles and zeros, independent of the
// sweep's walk): phase -180 and -135 deg, the gain 6 dB above that at
// omega_180, and eq. 2.14's tau_p from the phase at 2 omega_180.
TEST(BandwidthSweep, CrossingsAgreeWithBodeAtEveryDelay) {
  for (const char* name : {"utility-uav", "vra-105", "f8-dfbw-landing"}) {
    const lti::StateSpace p = airframe::load_catalogue_aircraft(name).pilot_model();
    // Moved from the sweep that was built, which is then destroyed: the walk
    // must not refer to it (reproduce hq keeps its sweeps in a map).
    std::optional<BandwidthSweep> built(std::in_place, lti::DelayedSystem(p));
    const BandwidthSweep sweep = std::move(*built);
    built.reset();
    for (double d : {0.05, 0.07, 0.2, 0.4}) {  // (with none, a VRA's phase never reaches -180 deg)
      const BandwidthResult r = sweep.at(d);
      ASSERT_TRUE(r.omega_180_rad_s && r.omega_bw_phase_rad_s && r.omega_bw_gain_rad_s && r.tau_p_s) << name << " " << d;
      const double w180 = *r.omega_180_rad_s;
      auto at = [&](double w) { return lti::bode(p, {w}, d); };
      const lti::Bode gain = at(*r.omega_bw_gain_rad_s), phase = at(*r.omega_bw_phase_rad_s), b180 = at(w180),
                      b2 = at(2 * w180);
      EXPECT_NEAR(b180.phase_deg[0], -180.0, 1e-9) << name << " " << d;
      EXPECT_NEAR(phase.phase_deg[0], -135.0, 1e-9) << name << " " << d;
      EXPECT_NEAR(gain.mag_db[0] - b180.mag_db[0], 6.0, 1e-9) << name << " " << d;
      const double tau_p = -(b2.phase_deg[0] + 180.0) / (180.0 / std::numbers::pi * 2 * w180);
      EXPECT_NEAR(*r.tau_p_s, tau_p, 1e-12) << name << " " << d;
    }
  }
}

// FactoredColumns' row solve against a dense complex solve of
// c (jw I - A)^{-1} b_i for a dense 5 x 5 A, from 1e-3 to 1e4 rad/s.
TEST(FactoredColumns, AgreeWithADenseSolve) {
  Matrix A(5, 5), B(5, 3), c(1, 5);
  A << -1, 4, 0.5, 0, 2, -3, -0.2, 1, 0.3, 0, 0.7, -5, -2, 1, 0.1, 0, 0.4, -1, -0.5, 3, 1, 0, 0.2, -4, -1;
  B << 1, 0, 0.5, 0, 2, -1, 0.3, 0, 0, -1, 1, 2, 0.5, 0.5, 0;
  c << 0.2, -1, 0, 3, 0.7;
  const FactoredColumns f(A, B, c);
  for (double w : {1e-3, 0.3, 1.0, 2.7, 40.0, 1e4}) {
    std::complex<double> out[3];
    f(w, out);
    const Eigen::MatrixXcd M = std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(5, 5) - A.cast<std::complex<double>>();
    const Eigen::MatrixXcd dense = c.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>());
    for (int j = 0; j < 3; ++j) EXPECT_LT(std::abs(out[j] - dense(0, j)), 1e-13 * std::abs(dense(0, j))) << w << " " << j;
  }
}

// FactoredResponse with partial fractions (what Bandwidth evaluates): on
// every catalogue aircraft with 0.1 s added, within the form's 1e-10 bound
// of the elimination it replaces; on a third-order lag cascade (relative
// degree 3, whose terms cancel far above the spectrum, where the
// elimination takes over) within 1e-10 of the closed form. 1e-3 to 1e4 rad/s.
TEST(FactoredResponse, PartialFractionsStayWithinTheirBound) {
  for (const std::string& name : airframe::catalogue_names()) {
    const lti::DelayedSystem sys(airframe::load_catalogue_aircraft(name).pilot_model(), 0.1);
    const FactoredResponse fractions(sys, FactoredResponse::Evaluation::partial_fractions), eliminated(sys);
    for (double w = 1e-3; w <= 1e4; w *= 1.07)
      EXPECT_LE(std::abs(fractions(w) - eliminated(w)), 1e-10 * std::abs(eliminated(w))) << name << " " << w;
  }
  const lti::DelayedSystem lags = test::delayed({6.0}, {1.0, 6.0, 11.0, 6.0}, 0.05);
  const FactoredResponse fractions(lags, FactoredResponse::Evaluation::partial_fractions);
  for (double w = 1e-3; w <= 1e4; w *= 1.07) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> exact = 6.0 / ((s + 1.0) * (s + 2.0) * (s + 3.0)) * std::exp(-0.05 * s);
    EXPECT_LE(std::abs(fractions(w) - exact), 1e-10 * std::abs(exact)) << w;
  }
}

// The partial-fraction form is used for a well-conditioned A and falls
// back to the elimination for a defective one (a Jordan block, no basis of
// eigenvectors) and, frequency by frequency, where its terms cancel (a
// relative degree of three, far above the spectrum): both agree with a
// dense complex solve.
TEST(FactoredColumns, ModalFormWhereWellConditionedEliminationElsewhere) {
  auto dense = [](const Matrix& A, const Matrix& B, const Matrix& c, double w) {
    const auto n = A.rows();
    const Eigen::MatrixXcd M = std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
    return Eigen::MatrixXcd(c.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>()));
  };
  // A chain of three first-order lags (relative degree 3 from b_0) and a
  // direct path (relative degree 1 from b_1), the states in mixed units.
  Matrix A(3, 3), B(3, 2), c(1, 3);
  A << -1, 0, 0, 200, -3, 0, 0, 0.01, -7;
  B << 1, 0, 0, 0, 0, 5;
  c << 0, 0, 30;
  const FactoredColumns chain(A, B, c);
  EXPECT_TRUE(chain.modal());
  for (double w : {1e-3, 0.5, 3.0, 20.0, 1e3, 1e5}) {
    std::complex<double> out[2];
    chain(w, out);
    const Eigen::MatrixXcd ref = dense(A, B, c, w);
    for (int j = 0; j < 2; ++j) EXPECT_LT(std::abs(out[j] - ref(0, j)), 1e-12 * std::abs(ref(0, j))) << w << " " << j;
  }
  Matrix J(3, 3), Bj(3, 1), cj(1, 3);
  J << -2, 1, 0, 0, -2, 1, 0, 0, -2;
  Bj << 0, 0, 1;
  cj << 1, 0.5, 0;
  const FactoredColumns jordan(J, Bj, cj);
  EXPECT_FALSE(jordan.modal());
  for (double w : {1e-3, 2.0, 1e3}) {
    std::complex<double> out[1];
    jordan(w, out);
    const Eigen::MatrixXcd ref = dense(J, Bj, cj, w);
    EXPECT_LT(std::abs(out[0] - ref(0, 0)), 1e-13 * std::abs(ref(0, 0))) << w;
  }
}

}  // namespace
}  // namespace reckon::hq
