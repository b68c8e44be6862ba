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

// y = A x for a small column-major n x n A (explicit loops: Eigen's dynamic
// GEMV path costs more than the arithmetic at n = 3).
inline void small_matvec(const double* A, int n, const double* x, double* y) {
  for (int i = 0; i < n; ++i) y[i] = 0.0;
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    const double* col = A + j * n;
    for (int i = 0; i < n; ++i) y[i] += col[i] * xj;
  }
}

}  // namespace reckon::sim
