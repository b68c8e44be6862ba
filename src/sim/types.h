#pragma once
// Fixed-capacity Eigen types for the step loop: dynamic size up to a compile-
// time maximum, stored inline, so stepping never touches the heap.
#include <Eigen/Dense>

namespace reckon::sim {

inline constexpr int kMaxStates = 16;  // plant + actuators, or a compensator
inline constexpr int kMaxSignals = 4;  // telemetered signals (alpha, q, theta, ...)

using VecX = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStates, 1>;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStates, kMaxStates>;
using MatXin = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStates, 4>;
using MatXout = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxSignals, kMaxStates>;
using VecS = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxSignals, 1>;

// y = A x for a small column-major N x N A with N known at compile time:
// the compiler unrolls it completely. The sum for each y[i] runs over j in
// order, as in the run-time-n loop below, so both give identical results.
template <int N>
[[gnu::always_inline]] inline void small_matvec_fixed(const double* A, const double* x, double* y) {
  double acc[N];
  for (int i = 0; i < N; ++i) acc[i] = 0.0;
  for (int j = 0; j < N; ++j) {
    const double xj = x[j];
    for (int i = 0; i < N; ++i) acc[i] += A[j * N + i] * xj;
  }
  for (int i = 0; i < N; ++i) y[i] = acc[i];
}

// y = A x for a small column-major n x n A (explicit loops: Eigen's dynamic
// GEMV path costs more than the arithmetic at n = 3). The common sizes go
// to the unrolled kernels (plant, pilot, turbulence filter are 2..8 states).
[[gnu::always_inline]] inline void small_matvec(const double* A, int n, const double* x, double* y) {
  switch (n) {
    case 1: return small_matvec_fixed<1>(A, x, y);
    case 2: return small_matvec_fixed<2>(A, x, y);
    case 3: return small_matvec_fixed<3>(A, x, y);
    case 4: return small_matvec_fixed<4>(A, x, y);
    case 5: return small_matvec_fixed<5>(A, x, y);
    case 6: return small_matvec_fixed<6>(A, x, y);
    case 7: return small_matvec_fixed<7>(A, x, y);
    case 8: return small_matvec_fixed<8>(A, x, y);
    default: break;
  }
  for (int i = 0; i < n; ++i) y[i] = 0.0;
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    const double* col = A + j * n;
    for (int i = 0; i < n; ++i) y[i] += col[i] * xj;
  }
}

}  // namespace reckon::sim
