#pragma once
// Block-diagram connections with D terms. Delays: series adds them; parallel
// and feedback require the blocks to have none (put delays in with pade() or
// evaluate them exactly in the frequency domain) and throw otherwise.
#include "lti/state_space.h"

namespace reckon::lti {

// y = second(first(u)).
StateSpace series(const StateSpace& first, const StateSpace& second);
// y = a(u) + b(u).
StateSpace parallel(const StateSpace& a, const StateSpace& b);
// Closed loop of forward G with feedback H: u_G = r + sign * H(y), y = G(u_G).
// sign = -1 is negative feedback. Throws NumericalError if I - sign*D_H*D_G is
// singular (algebraic loop).
StateSpace feedback(const StateSpace& forward, const StateSpace& back, int sign = -1);
// Static gain block.
StateSpace gain(const Matrix& K);

}  // namespace reckon::lti
