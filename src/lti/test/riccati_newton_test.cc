// lti::lqr_newton / kalman_continuous_newton (Newton-Kleinman from a nearby
// solution) and lti::ContinuousLyapunov against closed forms, SLICOT's
// direct solutions (SB02OD, SB03MD) and, live, GNU Octave's care.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "common/number.h"
#include "lti/lyapunov.h"
#include "lti/riccati.h"
#include "lti_test_util.h"

namespace reckon::lti {
namespace {

using test::M;

double relative(const Matrix& a, const Matrix& b) { return (a - b).norm() / b.norm(); }

// A random system with a stable A (so that K = 0 stabilises) of size n.
struct Problem {
  Matrix A, B, Q, R;
};
Problem random_problem(int n, int m, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Problem p{Matrix(n, n), Matrix(n, m), Matrix(n, n), Matrix(m, m)};
  Matrix G(n, n), H(m, m);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) p.A(i, j) = normal(rng), G(i, j) = normal(rng);
    for (int j = 0; j < m; ++j) p.B(i, j) = normal(rng);
  }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) H(i, j) = normal(rng);
  p.A -= (p.A.eigenvalues().real().maxCoeff() + 0.3) * Matrix::Identity(n, n);
  p.Q = G * G.transpose();
  p.R = H * H.transpose() + 0.5 * Matrix::Identity(m, m);
  return p;
}

TEST(RiccatiNewton, ScalarClosedFormFromAFarStabilisingGain) {
  // a = b = q = r = 1: x = 1 + sqrt(2), K = x. Start from K = 5 (1 - 5 < 0).
  const LqrResult start{M({{5}}), M({{0}})};
  const auto x = lqr_newton(M({{1}}), M({{1}}), M({{1}}), M({{1}}), start, 20);
  ASSERT_TRUE(x);
  EXPECT_NEAR(x->S(0, 0), 1 + std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(x->K(0, 0), 1 + std::sqrt(2.0), 1e-14);
  // Kalman: x' = -x + w, y = x + v, q = r = 1: p = L = sqrt(2) - 1.
  const KalmanResult kstart{M({{3}}), M({{0}})};
  const auto kf = kalman_continuous_newton(M({{-1}}), M({{1}}), M({{1}}), M({{1}}), M({{1}}), kstart, 20);
  ASSERT_TRUE(kf);
  EXPECT_NEAR(kf->P(0, 0), std::sqrt(2.0) - 1, 1e-15);
  EXPECT_NEAR(kf->L(0, 0), std::sqrt(2.0) - 1, 1e-15);
}

TEST(RiccatiNewton, AgreesWithSb02odFromTheSolutionOfANearbyProblem) {
  for (int n : {3, 6, 9}) {
    const Problem p = random_problem(n, 2, 15u + static_cast<unsigned>(n));
    // The start: the solution for R and Q moved by 5 %.
    const LqrResult start = lqr(p.A, p.B, 1.05 * p.Q, 0.95 * p.R);
    const auto x = lqr_newton(p.A, p.B, p.Q, p.R, start);
    ASSERT_TRUE(x) << n;
    const LqrResult direct = lqr(p.A, p.B, p.Q, p.R);
    EXPECT_LT(relative(x->S, direct.S), 1e-12) << n;
    EXPECT_LT(relative(x->K, direct.K), 1e-12) << n;
    const Matrix res = p.A.transpose() * x->S + x->S * p.A - x->S * p.B * p.R.inverse() * p.B.transpose() * x->S + p.Q;
    EXPECT_LT(res.norm(), 1e-12 * (p.Q.norm() + 2 * p.A.norm() * x->S.norm())) << n;
    // The filter, from the filter for 5 % more process noise.
    const Matrix C = p.B.transpose(), G = Matrix::Identity(n, n);
    const KalmanResult kstart = kalman_continuous(p.A, G, C, 1.05 * p.Q, p.R);
    const auto kf = kalman_continuous_newton(p.A, G, C, p.Q, p.R, kstart);
    ASSERT_TRUE(kf) << n;
    const KalmanResult kdirect = kalman_continuous(p.A, G, C, p.Q, p.R);
    EXPECT_LT(relative(kf->P, kdirect.P), 1e-12) << n;
    EXPECT_LT(relative(kf->L, kdirect.L), 1e-12) << n;
  }
}

TEST(RiccatiNewton, ANonStabilisingStartIsRefused) {
  // a = 1 unstable; K = 0.5 leaves a - b K = 0.5 > 0: no Kleinman iteration.
  EXPECT_FALSE(lqr_newton(M({{1}}), M({{1}}), M({{1}}), M({{1}}), LqrResult{M({{0.5}}), M({{0}})}));
  // Too few steps from a far start: refused, not a half-converged answer.
  EXPECT_FALSE(lqr_newton(M({{1}}), M({{1}}), M({{1}}), M({{1}}), LqrResult{M({{1e6}}), M({{0}})}, 3));
}

TEST(ContinuousLyapunov, SchurOnceIsSb03mdToTheBitAndEigensSchurToRoundOff) {
  const Problem p = random_problem(7, 1, 99u);
  const ContinuousLyapunov once(p.A);
  const ContinuousLyapunov eigen = ContinuousLyapunov::from_eigen_schur(p.A);
  const double abscissa = p.A.eigenvalues().real().maxCoeff();
  EXPECT_NEAR(once.spectral_abscissa(), abscissa, 1e-12);
  EXPECT_NEAR(eigen.spectral_abscissa(), abscissa, 1e-12);
  for (double scale : {1.0, 3.5}) {
    const Matrix Q = scale * p.Q;
    const Matrix direct = lyapunov_continuous(p.A, Q);
    EXPECT_TRUE(once.solve(Q) == direct) << "SB03MD with FACT = 'F' after the same DGEES";
    EXPECT_LT(relative(eigen.solve(Q), direct), 1e-13);
  }
  // A complex pair in a 2 x 2 block Eigen does not standardise.
  const Matrix A2 = M({{-1, 5, 0.3}, {-0.7, -2, 1}, {0, 0.2, -4}});
  const Matrix Q2 = M({{2, 0.1, 0}, {0.1, 1, 0.3}, {0, 0.3, 3}});
  EXPECT_LT(relative(ContinuousLyapunov::from_eigen_schur(A2).solve(Q2), lyapunov_continuous(A2, Q2)), 1e-13);
}

#ifdef RECKON_OCTAVE
std::string octave_literal(const Matrix& m) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) s << m(i, j) << (j + 1 < m.cols() ? "," : "");
    s << (i + 1 < m.rows() ? ";" : "");
  }
  s << "]";
  return s.str();
}

// Octave's care(A, B, Q, R), printed row by row with 17 digits.
Matrix octave_care(const Problem& p) {
  const std::string script = "pkg load control; X = care(" + octave_literal(p.A) + "," + octave_literal(p.B) + "," +
                             octave_literal(p.Q) + "," + octave_literal(p.R) + "); printf('%.17g,', X'(:)');";
  const std::string command = std::string(RECKON_OCTAVE) + " --no-gui -q --eval \"" + script + "\" </dev/null 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  if (pclose(pipe) != 0) throw std::runtime_error("octave failed: " + command + "\n" + out);
  if (!out.empty() && out.back() == ',') out.pop_back();
  const std::vector<double> v = parse_number_list("octave care", out);
  const Eigen::Index n = p.A.rows();
  if (static_cast<Eigen::Index>(v.size()) != n * n) throw std::runtime_error("octave printed " + out);
  Matrix X(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) X(i, j) = v[static_cast<std::size_t>(i * n + j)];
  return X;
}

TEST(RiccatiNewton, MatchesOctaveCare) {
  for (int n : {2, 5, 8}) {
    const Problem p = random_problem(n, 1, 7u + static_cast<unsigned>(n));
    const auto x = lqr_newton(p.A, p.B, p.Q, p.R, lqr(p.A, p.B, 1.1 * p.Q, p.R));
    ASSERT_TRUE(x) << n;
    EXPECT_LT(relative(x->S, octave_care(p)), 1e-10) << n;
  }
}
#endif

}  // namespace
}  // namespace reckon::lti
