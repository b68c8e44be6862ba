#include "lti/matrix_exponential.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "lti/discretise.h"
#include "lti/riccati.h"
#include "lti/time_response.h"
#include "lti_test_util.h"

namespace reckon::lti {
namespace {
using test::M;

TEST(Expm, RotationAndNilpotent) {
  const double t = 0.7;
  const Matrix r = expm(M({{0, t}, {-t, 0}}));
  EXPECT_NEAR(r(0, 0), std::cos(t), 1e-15);
  EXPECT_NEAR(r(0, 1), std::sin(t), 1e-15);
  const Matrix n = expm(M({{0, 1, 0}, {0, 0, 1}, {0, 0, 0}}));
  EXPECT_NEAR(n(0, 2), 0.5, 1e-15);
  EXPECT_NEAR(n(0, 1), 1.0, 1e-15);
}

TEST(VanLoan, MatchesAnalyticIntegralForDiagonalIncludingZeroEigenvalue) {
  // A = diag(-2, 0, 0.5): gamma_i = (e^{a_i tau} - 1)/a_i b_i, or tau b_i at a_i = 0
  // -- the singular case that A^{-1}(e^{A tau} - I) of eq. 4.11 cannot do.
  const double tau = 0.383;
  const Matrix A = M({{-2, 0, 0}, {0, 0, 0}, {0, 0, 0.5}});
  const Matrix B = M({{1, 2}, {3, 4}, {5, 6}});
  const DelayIntegral d = van_loan(A, B, tau);
  const double a[3] = {-2, 0, 0.5};
  for (int i = 0; i < 3; ++i) {
    const double f = a[i] == 0 ? tau : (std::exp(a[i] * tau) - 1) / a[i];
    EXPECT_NEAR(d.phi(i, i), std::exp(a[i] * tau), 1e-15);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(d.gamma(i, j), f * B(i, j), 1e-14);
  }
  EXPECT_THROW(van_loan(A, B, -1.0), InputError);
}

TEST(VanLoan, ShortPeriodWithThetaAgreesWithInverseFormulaWhereItExists) {
  // For the 2-state (alpha, q) block A is invertible and eq. 4.11 (with the
  // product corrected to A^{-1}(e^{A tau} - I) B) must agree.
  const Matrix A = M({{-1.2, 1.0}, {-4.0, -2.5}});
  const Matrix B = M({{-0.1}, {-8.0}});
  const double tau = 0.2;
  const DelayIntegral d = van_loan(A, B, tau);
  const Matrix eq411 = A.inverse() * (expm(A * tau) - Matrix::Identity(2, 2)) * B;
  EXPECT_NEAR((d.gamma - eq411).norm(), 0, 1e-14);
}

TEST(Discretise, ScalarZeroOrderHold) {
  const DiscreteStateSpace d = c2d_zoh(test::lag(3.0), 0.1);
  EXPECT_NEAR(d.Ad(0, 0), std::exp(-0.3), 1e-15);
  EXPECT_NEAR(d.Bd(0, 0), 1 - std::exp(-0.3), 1e-15);
  EXPECT_THROW(c2d_zoh(test::lag(3.0), 0.0), InputError);
}

TEST(TimeResponse, StepImpulseAndLsimClosedForms) {
  const std::vector<double> t = {0, 0.1, 0.5, 1.0, 3.0};
  const Matrix y = step_response(test::lag(2.0), t, 0.1);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double te = t[k] - 0.1;
    EXPECT_NEAR(y(0, k), te < 0 ? 0.0 : 1 - std::exp(-2 * te), 1e-14);
  }
  const Matrix h = impulse_response(test::lag(2.0), t);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(h(0, k), 2 * std::exp(-2 * t[k]), 1e-13);
  // A ramp into an integrator: y = t^2/2, exact with first-order hold even on an uneven grid.
  const std::vector<double> tr = {0, 0.3, 0.35, 1.0, 2.5};
  Matrix u(1, 5);
  for (int k = 0; k < 5; ++k) u(0, k) = tr[k];
  const Matrix yr = lsim(test::integrator(), u, tr, Vector::Zero(1));
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(yr(0, k), tr[k] * tr[k] / 2, 1e-13);
}

TEST(TimeResponse, EffectiveDelayOfLagAndIntegratorPlusDelay) {
  // 1/(s (s+1)): the steepest tangent is the asymptote t - 1, so 1 s; a pure
  // delay adds to it.
  const StateSpace g(M({{0, 1}, {0, -1}}), M({{0}, {1}}), M({{1, 0}}), M({{0}}));
  EXPECT_NEAR(effective_delay_s(g), 1.0, 1e-9);
  EXPECT_NEAR(effective_delay_s(g, 0.2), 1.2, 1e-9);
  // Two equal lags 1/(s+1)^2: steepest at t = 1 where y = 1 - 2/e, y' = 1/e,
  // so t_eff = 1 - (1 - 2/e) e = 3 - e.
  const StateSpace two(M({{-1, 1}, {0, -1}}), M({{0}, {1}}), M({{1, 0}}), M({{0}}));
  EXPECT_NEAR(effective_delay_s(two), 3 - std::exp(1.0), 1e-9);
}

TEST(Riccati, ScalarClosedForms) {
  // a = 1, b = 1, q = 1, r = 1: 2x - x^2 + 1 = 0 -> x = 1 + sqrt(2).
  EXPECT_NEAR(care(M({{1}}), M({{1}}), M({{1}}), M({{1}}))(0, 0), 1 + std::sqrt(2.0), 1e-12);
  // Discrete: x = a^2 x - a^2 x^2/(r + x) + q with a = 2, q = r = 1:
  // x^2 - 4x - 1 = 0 -> x = 2 + sqrt(5).
  EXPECT_NEAR(dare(M({{2}}), M({{1}}), M({{1}}), M({{1}}))(0, 0), 2 + std::sqrt(5.0), 1e-11);
  const LqrResult k = lqr(M({{1}}), M({{1}}), M({{1}}), M({{1}}));
  EXPECT_NEAR(k.K(0, 0), 1 + std::sqrt(2.0), 1e-12);
  // Kalman: x' = -x + w, y = x + v, q = 1, r = 1: -2p - p^2 + 1 = 0 -> p = sqrt(2) - 1.
  const KalmanResult kf = kalman_continuous(M({{-1}}), M({{1}}), M({{1}}), M({{1}}), M({{1}}));
  EXPECT_NEAR(kf.P(0, 0), std::sqrt(2.0) - 1, 1e-12);
  EXPECT_NEAR(kf.L(0, 0), std::sqrt(2.0) - 1, 1e-12);
}

TEST(Riccati, ResidualIsZeroForARandomishSystemAndBadInputIsRejected) {
  const Matrix A = M({{0, 1, 0}, {-2, -0.3, 1}, {0.5, 0, -1}});
  const Matrix B = M({{0}, {1}, {0.2}});
  const Matrix Q = M({{2, 0, 0}, {0, 1, 0}, {0, 0, 0.5}});
  const Matrix R = M({{0.3}});
  const Matrix X = care(A, B, Q, R);
  const Matrix res = A.transpose() * X + X * A - X * B * R.inverse() * B.transpose() * X + Q;
  EXPECT_LT(res.norm(), 1e-10);
  // Closed loop is stable.
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(A - B * R.inverse() * B.transpose() * X).eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) EXPECT_LT(ev(i).real(), 0);
  EXPECT_THROW(care(A, B, Q, M({{-1}})), InputError);
  EXPECT_THROW(care(A, B, M({{1, 2}, {3, 4}}), R), InputError);
  // Not stabilisable: an unstable mode B cannot reach.
  EXPECT_THROW(care(M({{1, 0}, {0, -1}}), M({{0}, {1}}), M({{1, 0}, {0, 1}}), M({{1}})), NumericalError);
}

}  // namespace
}  // namespace reckon::lti
