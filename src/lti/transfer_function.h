#pragma once
// SISO transfer functions num(s)/den(s) e^{-s delay}, coefficients in
// descending powers of s (the MATLAB/Octave convention).
#include <complex>

#include "lti/state_space.h"

namespace reckon::lti {

struct TransferFunction {
  Vector num;  // descending powers
  Vector den;  // descending powers, den(0) != 0 after normalise()
  double delay_s = 0.0;

  std::complex<double> eval(std::complex<double> s) const;  // without the delay
  // Strips leading zeros and scales so den is monic.
  TransferFunction normalised() const;
};

// Controllable canonical realisation. Throws InputError if improper.
StateSpace to_state_space(const TransferFunction& tf);
// num/den of one channel: den = det(sI - A), num from the channel's zeros and
// its high-frequency gain (exact for minimal or not; no cancellation done).
TransferFunction to_transfer_function(const StateSpace& sys, int output = 0, int input = 0);

// Polynomial helpers (descending powers).
Vector poly_multiply(const Vector& a, const Vector& b);
Vector poly_add(const Vector& a, const Vector& b);
Vector poly_from_roots(const Eigen::VectorXcd& roots);
Eigen::VectorXcd poly_roots(const Vector& p);

}  // namespace reckon::lti
