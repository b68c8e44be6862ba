// lti::lyapunov_continuous / lyapunov_discrete (SLICOT SB03MD) against
// closed forms and, live, against GNU Octave's lyap and dlyap.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "common/error.h"
#include "common/number.h"
#include "lti/lyapunov.h"
#include "lti_test_util.h"

namespace reckon::lti {
namespace {

using test::M;

TEST(Lyapunov, ContinuousDiagonalClosedForm) {
  // (a_i + a_j) X_ij = -Q_ij.
  const Matrix A = M({{-1, 0, 0}, {0, -2, 0}, {0, 0, -5}});
  const Matrix Q = M({{2, 0.5, -1}, {0.5, 3, 0.25}, {-1, 0.25, 4}});
  const Matrix X = lyapunov_continuous(A, Q);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(X(i, j), -Q(i, j) / (A(i, i) + A(j, j)), 1e-15);
}

TEST(Lyapunov, ContinuousSecondOrderVariance) {
  // x'' + 2 zeta w x' + w^2 x = n, E n(t) n(t+s) = q delta(s): the stationary
  // variances are q/(4 zeta w^3) (position) and q/(4 zeta w) (rate), and the
  // two are uncorrelated.
  const double w = 2.3, zeta = 0.35, q = 0.7;
  const Matrix A = M({{0, 1}, {-w * w, -2 * zeta * w}});
  const Matrix Q = M({{0, 0}, {0, q}});
  const Matrix X = lyapunov_continuous(A, Q);
  EXPECT_NEAR(X(0, 0), q / (4 * zeta * w * w * w), 1e-14);
  EXPECT_NEAR(X(1, 1), q / (4 * zeta * w), 1e-14);
  EXPECT_NEAR(X(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(X(1, 0), 0.0, 1e-14);
}

TEST(Lyapunov, DiscreteDiagonalClosedForm) {
  // X_ij = Q_ij / (1 - a_i a_j).
  const Matrix A = M({{0.9, 0}, {0, -0.5}});
  const Matrix Q = M({{1, 0.3}, {0.3, 2}});
  const Matrix X = lyapunov_discrete(A, Q);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(X(i, j), Q(i, j) / (1 - A(i, i) * A(j, j)), 1e-14);
}

TEST(Lyapunov, NonUniqueSolutionIsANumericalError) {
  // A and -A' share the eigenvalue 0 (a free integrator): no unique X.
  EXPECT_THROW(lyapunov_continuous(M({{0, 1}, {0, -1}}), M({{1, 0}, {0, 1}})), NumericalError);
  // A has the reciprocal pair 2, 1/2.
  EXPECT_THROW(lyapunov_discrete(M({{2, 0}, {0, 0.5}}), M({{1, 0}, {0, 1}})), NumericalError);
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

// X from Octave's control package, printed row by row with 17 digits.
Matrix octave_solution(const std::string& function, const Matrix& A, const Matrix& Q) {
  const std::string script = "pkg load control; X = " + function + "(" + octave_literal(A) + "," + octave_literal(Q) +
                             "); printf('%.17g,', X'(:)');";
  // (Octave 7 prints a harmless "ignoring execution_exception" on exit to stderr.)
  const std::string command = std::string(RECKON_OCTAVE) + " --no-gui -q --eval \"" + script + "\" </dev/null 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  if (status != 0) throw std::runtime_error("octave failed: " + command + "\n" + out);
  if (!out.empty() && out.back() == ',') out.pop_back();
  const std::vector<double> v = parse_number_list("octave " + function, out);
  const Eigen::Index n = A.rows();
  if (static_cast<Eigen::Index>(v.size()) != n * n) throw std::runtime_error("octave printed " + out);
  Matrix X(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) X(i, j) = v[static_cast<std::size_t>(i * n + j)];
  return X;
}

TEST(Lyapunov, MatchesOctaveLyapAndDlyap) {
  std::mt19937_64 rng(20001);
  std::normal_distribution<double> normal;
  for (int n : {2, 4, 7}) {
    Matrix A(n, n), G(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        A(i, j) = normal(rng);
        G(i, j) = normal(rng);
      }
    const Matrix Q = G * G.transpose();
    // Stable continuous A, and a Schur-stable discrete one.
    const double shift = A.eigenvalues().real().maxCoeff() + 0.5;
    const Matrix Ac = A - shift * Matrix::Identity(n, n);
    const Matrix Ad = A / (A.eigenvalues().cwiseAbs().maxCoeff() + 0.3);
    const Matrix Xc = lyapunov_continuous(Ac, Q), Xd = lyapunov_discrete(Ad, Q);
    const Matrix Oc = octave_solution("lyap", Ac, Q), Od = octave_solution("dlyap", Ad, Q);
    EXPECT_LT((Xc - Oc).cwiseAbs().maxCoeff(), 1e-10 * Oc.cwiseAbs().maxCoeff()) << "lyap, n = " << n;
    EXPECT_LT((Xd - Od).cwiseAbs().maxCoeff(), 1e-10 * Od.cwiseAbs().maxCoeff()) << "dlyap, n = " << n;
    // And the equations themselves.
    EXPECT_LT((Ac * Xc + Xc * Ac.transpose() + Q).cwiseAbs().maxCoeff(), 1e-11 * Q.cwiseAbs().maxCoeff());
    EXPECT_LT((Ad * Xd * Ad.transpose() - Xd + Q).cwiseAbs().maxCoeff(), 1e-11 * Q.cwiseAbs().maxCoeff());
  }
}
#endif

}  // namespace
}  // namespace reckon::lti
