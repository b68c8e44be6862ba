#pragma once
// Lyapunov equations through SLICOT SB03MD (Bartels-Stewart on the real
// Schur form), the routine behind Octave's lyap and dlyap:
//   continuous  A X + X A' + Q = 0    (the stationary covariance of
//               x' = A x + w with E w(t) w(t+s)' = Q delta(s), A stable)
//   discrete    A X A' - X + Q = 0    (the same for x+ = A x + w, E w w' = Q)
// Q must be square, of A's size and symmetric; X is returned symmetric.
#include "lti/state_space.h"

namespace reckon::lti {

// NumericalError when A and -A' share an eigenvalue (continuous) or A has a
// pair of reciprocal eigenvalues (discrete): then X is not unique.
Matrix lyapunov_continuous(const Matrix& A, const Matrix& Q);
Matrix lyapunov_discrete(const Matrix& A, const Matrix& Q);

}  // namespace reckon::lti
