#include "lti/system_balancing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "common/error.h"

namespace reckon::lti {
namespace {

std::complex<double> response(const Matrix& A, const Matrix& B, const Matrix& C, double w) {
  const auto n = A.rows();
  const Eigen::MatrixXcd M = std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
  return (C.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>()))(0, 0);
}

// A model whose states are in units six decades apart (a pitch rate in
// rad/s beside a Pade state scaled by 1e6): balancing equalises the row and
// column norms, the scaling is a diagonal similarity by powers of ten
// (TB01ID's SCLFAC), and the transfer function is unchanged.
TEST(BalanceSystem, DiagonalSimilarityThatKeepsTheTransferFunction) {
  Matrix A(3, 3), B(3, 1), C(1, 3);
  A << -1.0, 2e6, 0.0, -3e-6, -2.0, 1e-6, 0.0, 4e5, -30.0;
  B << 0.0, 1e-6, 1.0;
  C << 1.0, 0.0, 1e-5;
  Matrix a = A, b = B, c = C;
  const Vector d = balance_system(a, b, c);
  ASSERT_EQ(d.size(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(d(i), 0.0);
    EXPECT_NEAR(std::log10(d(i)), std::round(std::log10(d(i))), 1e-12) << "a power of ten: " << d(i);
  }
  // a = D^{-1} A D, b = D^{-1} B, c = C D, entry by entry to round-off.
  const Matrix a_ref = d.cwiseInverse().asDiagonal() * A * d.asDiagonal();
  const Matrix b_ref = d.cwiseInverse().asDiagonal() * B, c_ref = C * d.asDiagonal();
  EXPECT_LE((a - a_ref).cwiseAbs().maxCoeff(), 1e-15 * a_ref.cwiseAbs().maxCoeff());
  EXPECT_LE((b - b_ref).cwiseAbs().maxCoeff(), 1e-15 * b_ref.cwiseAbs().maxCoeff());
  EXPECT_LE((c - c_ref).cwiseAbs().maxCoeff(), 1e-15 * c_ref.cwiseAbs().maxCoeff());
  // The off-diagonal spread of the scaled A is far smaller than of A.
  auto spread = [](const Matrix& m) {
    double lo = INFINITY, hi = 0.0;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j)
        if (i != j && m(i, j) != 0.0) {
          lo = std::min(lo, std::abs(m(i, j)));
          hi = std::max(hi, std::abs(m(i, j)));
        }
    return hi / lo;
  };
  EXPECT_LT(spread(a), 1e-6 * spread(A));
  for (double w : {1e-3, 0.7, 5.0, 300.0}) {
    const std::complex<double> g = response(A, B, C, w), gb = response(a, b, c, w);
    EXPECT_LT(std::abs(gb - g), 1e-13 * std::abs(g)) << w;
  }
}

TEST(BalanceSystem, RejectsNonFiniteInput) {
  Matrix A = Matrix::Identity(2, 2), B = Matrix::Ones(2, 1), C = Matrix::Ones(1, 2);
  A(0, 1) = NAN;
  EXPECT_THROW(balance_system(A, B, C), InputError);
}

}  // namespace
}  // namespace reckon::lti
