#pragma once
// Matrix exponential and the Van Loan block exponential.
#include "lti/state_space.h"

namespace reckon::lti {

// e^{M}, scaling and squaring with a Pade approximant (Eigen's
// MatrixFunctions, Higham 2005).
Matrix expm(const Matrix& M);

struct DelayIntegral {
  Matrix phi;    // e^{A tau}
  Matrix gamma;  // integral_0^tau e^{As} ds B
};

// Van Loan: expm([[A, B], [0, 0]] tau) = [[phi, gamma], [0, I]]. Valid for
// singular A (thesis eq. 4.11 with A^{-1} is not). This is also the ZOH
// discretisation and the predictor's phi/Gamma (eq. 4.12).
DelayIntegral van_loan(const Matrix& A, const Matrix& B, double tau_s);

}  // namespace reckon::lti
