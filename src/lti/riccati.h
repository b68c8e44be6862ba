#pragma once
// Algebraic Riccati equations, LQR and steady-state Kalman gains through
// SLICOT (SB02OD), the library MATLAB and Octave rest on.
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

}  // namespace reckon::lti
