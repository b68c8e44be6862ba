#pragma once
// Algebraic Riccati equations, LQR and steady-state Kalman gains through
// SLICOT (SB02OD), the library MATLAB and Octave rest on.
#include <optional>

#include "lti/state_space.h"

namespace reckon::lti {

// Stabilising X of A'X + XA - XBR^{-1}B'X + Q = 0.
Matrix care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);
// Stabilising X of A'XA - X - A'XB(R + B'XB)^{-1}B'XA + Q = 0.
Matrix dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);

struct LqrResult {
  Matrix K;  // u = -Kx
  Matrix S;  // Riccati solution
};
LqrResult lqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);

struct KalmanResult {
  Matrix L;  // x_hat' = A x_hat + B u + L (y - C x_hat)
  Matrix P;  // steady-state error covariance
};
// Continuous steady-state Kalman filter for x' = Ax + Bu + Gw, y = Cx + v,
// E{ww'} = Qn, E{vv'} = Rn (thesis eq. 5.8-5.9).
KalmanResult kalman_continuous(const Matrix& A, const Matrix& G, const Matrix& C, const Matrix& Qn,
                               const Matrix& Rn);

// Newton-Kleinman (Kleinman 1968): the stabilising solution of the same
// equation refined from a nearby one, e.g. the previous step of a parameter
// search. From the gain K_0 = start.K (A - B K_0 must be stable), each step
// solves the Lyapunov equation of the closed loop,
//   (A - B K_k)' X_{k+1} + X_{k+1} (A - B K_k) + Q + K_k' R K_k = 0,
// K_{k+1} = R^{-1} B' X_{k+1}, converging quadratically to the stabilising
// X; it stops when a step moves X by at most 1e-10 of its norm (X_0 =
// start.S), or when the quadratic rate seen over the last two steps puts the
// new iterate's error below 1e-16 of its norm: X is the direct solution's to
// round-off. nullopt when an iterate's closed loop is not
// stable or the steps do not converge in max_steps: then call lqr().
std::optional<LqrResult> lqr_newton(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                                    const LqrResult& start, int max_steps = 8);
// The dual, for kalman_continuous's filter from a nearby filter start.
std::optional<KalmanResult> kalman_continuous_newton(const Matrix& A, const Matrix& G, const Matrix& C, const Matrix& Qn,
                                                     const Matrix& Rn, const KalmanResult& start, int max_steps = 8);

}  // namespace reckon::lti
