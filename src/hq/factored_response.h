#pragma once
// A delayed system's frequency response factored once per model, so that a
// criterion's walk up the frequency axis costs arithmetic, not a dense
// complex LU with heap allocation per point. Each path's rational part is
// reduced to upper Hessenberg form A = Q H Q^T (Eigen's Householder
// reduction); then
//   G(jw) = sum_i [c_i^T (jw I - H_i)^{-1} b_i + d_i] e^{-jw tau_i},
// with b_i = Q_i^T B_i and c_i^T = C_i Q_i, and (jw I - H_i) x = b_i is
// solved by Gaussian elimination with adjacent-row pivoting in O(n^2). The
// delays enter analytically, so the same factorisation serves every delay of
// a sweep (with_extra_delay).
#include <complex>
#include <vector>

#include "lti/delayed_system.h"

namespace reckon::hq {

class FactoredResponse {
 public:
  FactoredResponse() = default;
  explicit FactoredResponse(const lti::DelayedSystem& sys);

  // G(jw) with every path's delay; w > 0.
  std::complex<double> operator()(double w_rad_s) const;
  // An upper bound on |G(jw')| for every w' >= w (infinity below the
  // bound's range): per path |d| + |c| |b| / (w - |H|_F), since
  // |(jw I - H)^{-1}| <= 1 / (w - |H|_2) and |H|_2 <= |H|_F. It decreases
  // with w, so a loop whose bound is small has no winding left above w.
  double tail_bound(double w_rad_s) const;
  // A lower bound on |G(jw')| for every w' >= w (0 when none is known):
  // the largest feedthrough less every other path's and every rational
  // part's tail.
  double tail_lower_bound(double w_rad_s) const;
  // The same factorisation with every path delayed by a further extra_delay_s.
  FactoredResponse with_extra_delay(double extra_delay_s) const;

 private:
  struct Path {
    int n = 0;
    std::vector<double> H;  // n x n upper Hessenberg, row-major
    std::vector<double> b, c;
    double d = 0.0;
    double delay_s = 0.0;
    double h_norm = 0.0, cb_norm = 0.0;  // |H|_F, |c| |b|
  };
  static std::complex<double> rational(const Path& p, double w);
  std::vector<Path> paths_;
};

// c (jw I - A)^{-1} [b_1 .. b_k] for one row c and several columns b_i:
// one Hessenberg factorisation and one elimination per frequency for all k
// (the OCM's pilot has three responses through one matrix and two through
// another). Values equal k FactoredResponses' to round-off.
class FactoredColumns {
 public:
  FactoredColumns(const lti::Matrix& A, const lti::Matrix& B, const lti::Matrix& c);
  int columns() const { return k_; }
  // out[i] = c (jw I - A)^{-1} b_i, i < columns().
  void operator()(double w_rad_s, std::complex<double>* out) const;

 private:
  int n_ = 0, k_ = 0;
  std::vector<double> H_;  // n x n upper Hessenberg, row-major
  std::vector<double> B_;  // n x k, row-major (Q^T B)
  std::vector<double> c_;  // C Q
};

}  // namespace reckon::hq
