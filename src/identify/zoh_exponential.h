#pragma once
// The zero-order-hold pair of a small system on any scalar type T (double,
// or ceres::Jet for automatic derivatives through the exact discretisation):
// Van Loan's block exponential, as lti::van_loan,
//   expm([[A, B], [0, 0]] h) = [[Phi(h), Gamma(h)], [0, I]],
// by scaling and squaring with the diagonal [6/6] Pade approximant (Golub &
// Van Loan, Matrix Computations, Algorithm 9.3.1: ||M/2^j||_inf <= 1/2, the
// relative error bound 2^(3-2q) (q!)^2 / ((2q)! (2q+1)!) = 3.4e-16 for q = 6).
//
// Written here, not taken from Eigen: Eigen 3.4's MatrixFunctions (what
// lti::expm uses) evaluates exp() by Pade only for float, double and long
// double and hands any other scalar to its Schur-Parlett MatrixFunction,
// which needs std::complex<T> and does not compile for ceres::Jet (checked
// with Debian's Eigen 3.4.0 and Ceres 2.1). The scaling power j depends only
// on the value part, so the derivative part follows the same arithmetic.
#include <Eigen/Dense>
#include <cmath>
#include <type_traits>

namespace reckon::identify {

template <class T>
double value_part(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) return static_cast<double>(x);
  else return x.a;  // ceres::Jet
}

template <class T, int N>
using SquareMatrix = Eigen::Matrix<T, N, N>;

template <class T, int N>
SquareMatrix<T, N> expm_pade6(const SquareMatrix<T, N>& M) {
  double norm = 0.0;  // infinity norm of the value part
  for (int i = 0; i < N; ++i) {
    double row = 0.0;
    for (int j = 0; j < N; ++j) row += std::abs(value_part(M(i, j)));
    norm = std::max(norm, row);
  }
  int squarings = 0;
  if (norm > 0.5) squarings = std::max(0, static_cast<int>(std::ceil(std::log2(norm / 0.5))));
  const SquareMatrix<T, N> A = M * T(std::ldexp(1.0, -squarings));
  constexpr int q = 6;
  SquareMatrix<T, N> X = SquareMatrix<T, N>::Identity(), Num = X, Den = X;
  double c = 1.0;
  for (int k = 1; k <= q; ++k) {
    c *= static_cast<double>(q - k + 1) / static_cast<double>((2 * q - k + 1) * k);
    X = (A * X).eval();
    Num += X * T(c);
    Den += X * T(k % 2 ? -c : c);
  }
  SquareMatrix<T, N> F = Den.partialPivLu().solve(Num);
  for (int s = 0; s < squarings; ++s) F = (F * F).eval();
  return F;
}

template <class T, int N>
struct ZohPair {
  SquareMatrix<T, N> phi;
  Eigen::Matrix<T, N, 1> gamma;
};

// (e^{A h}, integral_0^h e^{As} ds b) for one input; h may be a T (an input
// delay's fraction of a sample is differentiated through it).
template <class T, int N>
ZohPair<T, N> zoh_pair(const SquareMatrix<T, N>& A, const Eigen::Matrix<T, N, 1>& b, const T& h) {
  SquareMatrix<T, N + 1> M = SquareMatrix<T, N + 1>::Zero();
  M.template topLeftCorner<N, N>() = A * h;
  M.template topRightCorner<N, 1>() = b * h;
  const SquareMatrix<T, N + 1> E = expm_pade6<T, N + 1>(M);
  return {E.template topLeftCorner<N, N>(), E.template topRightCorner<N, 1>()};
}

}  // namespace reckon::identify
