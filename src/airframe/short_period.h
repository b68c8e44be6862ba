#pragma once
// Short-period state-space models and transfer functions of the bare
// airframe, body-axis sign (positive elevator = trailing edge down).
#include "airframe/derivatives.h"
#include "lti/state_space.h"
#include "lti/transfer_function.h"

namespace reckon::airframe {

// Eq. 4.4-4.9: x = [alpha (rad), q (rad/s)], u = delta_e (rad),
//   A = [[Z_alpha/u0, 1], [M_alpha + M_alpha_dot Z_alpha/u0, M_q + M_alpha_dot]]  (4.6)
//   B = [Z_delta_e/u0; M_delta_e + M_alpha_dot Z_delta_e/u0]                       (4.7)
//   C = [0 1], D = 0: the output is q                                            (4.8, 4.9)
lti::StateSpace short_period_model(const DimensionalDerivatives& d);

// The same with pitch attitude appended, theta' = q:
// x = [alpha, q, theta], u = delta_e (rad); outputs [theta (rad), q (rad/s)].
lti::StateSpace pitch_attitude_model(const DimensionalDerivatives& d);

// theta/delta_e = N_sp / (s Delta_sp) and q/delta_e = N_sp / Delta_sp
// (eq. A.2, A.3), body-axis sign, per rad.
lti::TransferFunction theta_per_elevator(const DimensionalDerivatives& d);
lti::TransferFunction q_per_elevator(const DimensionalDerivatives& d);

}  // namespace reckon::airframe
