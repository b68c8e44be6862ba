#pragma once
// Fixed-capacity Eigen types for the step loop: dynamic size up to a compile-
// time maximum, stored inline, so stepping never touches the heap.
#include <Eigen/Dense>

#include "common/small_matvec.h"  // small_matvec, with_state_count, for_each_state

namespace reckon::sim {

inline constexpr int kMaxStates = 16;  // plant + actuators, or a compensator
inline constexpr int kMaxSignals = 4;  // telemetered signals (alpha, q, theta, ...)

using VecX = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStates, 1>;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStates, kMaxStates>;
using MatXin = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStates, 4>;
using MatXout = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxSignals, kMaxStates>;
using VecS = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxSignals, 1>;

}  // namespace reckon::sim
