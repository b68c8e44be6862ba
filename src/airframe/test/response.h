#pragma once
// Direct evaluation of C (sI - A)^{-1} B + D for test oracles, independent of
// lti's frequency-response code.
#include <complex>

#include "lti/state_space.h"
#include "lti/transfer_function.h"

namespace reckon::airframe::test {

inline std::complex<double> eval_ss(const lti::StateSpace& sys, std::complex<double> s, int out = 0, int in = 0) {
  const int n = sys.n_states();
  Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - sys.A().cast<std::complex<double>>();
  Eigen::VectorXcd x = M.partialPivLu().solve(sys.B().col(in).cast<std::complex<double>>());
  return (sys.C().row(out).cast<std::complex<double>>() * x)(0) + sys.D()(out, in);
}

inline std::complex<double> eval_poly(const lti::Vector& p, std::complex<double> s) {
  std::complex<double> v = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) v = v * s + p(i);
  return v;
}

inline std::complex<double> eval_tf(const lti::TransferFunction& tf, std::complex<double> s) {
  return eval_poly(tf.num, s) / eval_poly(tf.den, s);
}

}  // namespace reckon::airframe::test
