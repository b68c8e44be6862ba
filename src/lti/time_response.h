#pragma once
// Step, impulse and arbitrary-input responses on a time grid, exact for the
// piecewise-linear (first-order-hold) or held input between grid points.
#include <vector>

#include "lti/state_space.h"

namespace reckon::lti {

// Output y(t_k) (rows = outputs, columns = times) of a unit step on `input`
// applied at t = 0, including the system delay plus extra_delay_s. t must be
// non-negative and non-decreasing.
Matrix step_response(const StateSpace& sys, const std::vector<double>& t_s, double extra_delay_s = 0.0,
                     int input = 0);
// Unit impulse at t = 0 (the derivative of the step response).
Matrix impulse_response(const StateSpace& sys, const std::vector<double>& t_s, double extra_delay_s = 0.0,
                        int input = 0);
// Simulate with u (rows = inputs, columns = times) linearly interpolated
// between grid points (Octave lsim's default), from state x0.
Matrix lsim(const StateSpace& sys, const Matrix& u, const std::vector<double>& t_s, const Vector& x0);

// Effective delay of a step response: where the tangent at the point of
// maximum slope crosses the initial value (thesis Figure 2.7). Found on the
// exact response by golden-section search around the steepest grid point of
// a fine internal grid. Requires a step that rises (or falls) monotonically
// at first; throws NumericalError when the response has no slope.
double effective_delay_s(const StateSpace& sys, double extra_delay_s = 0.0, int output = 0,
                         int input = 0);

}  // namespace reckon::lti
