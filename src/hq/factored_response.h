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
  // The same factorisation with every path delayed by a further extra_delay_s.
  FactoredResponse with_extra_delay(double extra_delay_s) const;

 private:
  struct Path {
    int n = 0;
    std::vector<double> H;  // n x n upper Hessenberg, row-major
    std::vector<double> b, c;
    double d = 0.0;
    double delay_s = 0.0;
  };
  static std::complex<double> rational(const Path& p, double w);
  std::vector<Path> paths_;
};

}  // namespace reckon::hq
