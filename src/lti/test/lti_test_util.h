#pragma once
#include "lti/state_space.h"

namespace reckon::lti::test {
inline Matrix M(std::initializer_list<std::initializer_list<double>> rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (auto& r : rows) {
    Eigen::Index j = 0;
    for (double v : r) m(i, j++) = v;
    ++i;
  }
  return m;
}
// First-order lag a/(s+a).
inline StateSpace lag(double a) { return StateSpace(M({{-a}}), M({{a}}), M({{1}}), M({{0}})); }
// Integrator 1/s.
inline StateSpace integrator() { return StateSpace(M({{0}}), M({{1}}), M({{1}}), M({{0}})); }
}  // namespace reckon::lti::test
