#include "lti/pade.h"

#include <cmath>

#include "common/error.h"

namespace reckon::lti {

TransferFunction pade(double delay_s, int order) {
  if (!std::isfinite(delay_s) || delay_s < 0) throw InputError("delay_s", format_number(delay_s), "must be finite and >= 0");
  if (order < 1 || order > 20) throw InputError("pade_order", std::to_string(order), "must be 1..20");
  if (delay_s == 0.0) return {Vector::Ones(1), Vector::Ones(1), 0.0};
  // Diagonal Pade approximant of e^{-s tau} (thesis eq. 2.10-2.11):
  // den coefficients c_k = (2n-k)! n! / ((2n)! k! (n-k)!) tau^k, num the same
  // with (-1)^k; stored in descending powers of s.
  const int n = order;
  Vector num(n + 1), den(n + 1);
  double c = 1.0;  // c_0
  for (int k = 0; k <= n; ++k) {
    if (k > 0) c *= static_cast<double>(n - k + 1) / (static_cast<double>(k) * (2 * n - k + 1)) * delay_s;
    den(n - k) = c;
    num(n - k) = (k % 2 ? -c : c);
  }
  return TransferFunction{num, den, 0.0}.normalised();
}

}  // namespace reckon::lti
