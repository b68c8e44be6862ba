#pragma once
// Zero-order-hold discretisation.
#include "lti/state_space.h"

namespace reckon::lti {

struct DiscreteStateSpace {
  Matrix Ad, Bd, Cd, Dd;
  double dt_s = 0.0;
};

// Throws InputError for a non-positive or non-finite rate. The system's delay
// is not folded in (a delay line does that at run time).
DiscreteStateSpace c2d_zoh(const StateSpace& sys, double dt_s);

}  // namespace reckon::lti
