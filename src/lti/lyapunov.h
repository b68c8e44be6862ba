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

// A X + X A' + Q = 0 for one A and several Q: A's real Schur form (the
// DGEES call inside SB03MD) is computed once and SB03MD is called with
// FACT = 'F', so each solve is the transformation and the triangular solve
// only. X is lyapunov_continuous(A, Q) to the bit. The Schur form also gives
// A's spectral abscissa (the largest real part of its eigenvalues), which the
// Newton-Kleinman iteration checks (riccati.h).
class ContinuousLyapunov {
 public:
  explicit ContinuousLyapunov(const Matrix& A);
  // The same from Eigen's real Schur form (Eigen::RealSchur, whose 2 x 2
  // blocks are not standardised; SB03MY does not need them to be): X equal
  // to lyapunov_continuous's to round-off, not to the bit, at about half the
  // cost for the small matrices here (no LAPACK DNRM2 per reflector). For
  // iterations whose answer does not rest on one solve (Newton-Kleinman).
  static ContinuousLyapunov from_eigen_schur(const Matrix& A);
  Matrix solve(const Matrix& Q) const;
  double spectral_abscissa() const { return abscissa_; }

 private:
  ContinuousLyapunov() = default;
  Matrix schur_, u_;  // A = U S U'
  double abscissa_ = 0.0;
};

}  // namespace reckon::lti
