#include "lti/discretise.h"

#include <cmath>

#include "common/error.h"
#include "lti/matrix_exponential.h"

namespace reckon::lti {

DiscreteStateSpace c2d_zoh(const StateSpace& sys, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0) throw InputError("dt_s", format_number(dt_s), "sample time must be finite and > 0");
  const DelayIntegral d = van_loan(sys.A(), sys.B(), dt_s);
  return {d.phi, d.gamma, sys.C(), sys.D(), dt_s};
}

}  // namespace reckon::lti
