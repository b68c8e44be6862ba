#pragma once
// The eq. 4.13 gains K phi(tau) and K Gamma(tau) at a horizon tau that
// changes at run time (a predictor following the measured link delay,
// issue 7 item 8), without allocation:
//
//   phi(tau) = e^{A tau},  Gamma(tau) = int_0^tau e^{A s} ds B     (eq. 4.11-4.12)
//
// Built once: a table of K phi and K Gamma on a grid tau_k = k h, anchored
// every few points by the Van Loan exponential and filled between anchors
// by the semigroup steps phi(tau + h) = phi(tau) phi(h), Gamma(tau + h) =
// Gamma(tau) + phi(tau) Gamma(h). Evaluated at tau = k h + r (0 <= r < h)
// exactly, not interpolated: K phi(tau) = K phi(kh) e^{A r} and
// K Gamma(tau) = K Gamma(kh) + K phi(kh) Gamma(r), both from the Taylor
// series of e^{A r} applied to the row K phi(kh) (|A r| is small, so the
// series converges in a handful of terms). Only row-vector products: a few
// hundred flops per call, cheap enough for every display frame.
#include <vector>

#include "lti/state_space.h"

namespace reckon::compensate {

class HorizonGains {
 public:
  HorizonGains() = default;
  // A (n x n), B (n x 1), K (1 x n); horizons 0..max_horizon_s on a grid of
  // grid_s. InputError naming max_horizon_s / grid_s when not finite and > 0.
  HorizonGains(const lti::Matrix& A, const lti::Matrix& B, const lti::Matrix& K, double max_horizon_s,
               double grid_s = 0.005);

  // Writes K phi(tau) into K_phi (1 x n, already sized) and returns
  // K Gamma(tau). InputError naming horizon_s outside [0, max_horizon_s].
  double evaluate(double tau_s, lti::Matrix& K_phi) const;
  double max_horizon_s() const { return max_s_; }
  int n_states() const { return n_; }
  bool empty() const { return n_ < 0; }

 private:
  int n_ = -1;
  double h_ = 0, max_s_ = 0;
  lti::Matrix A_;                  // n x n
  lti::Vector B_;                  // n
  std::vector<double> rows_;       // (N + 1) x n: K phi(k h)
  std::vector<double> gammas_;     // N + 1: K Gamma(k h)
  mutable std::vector<double> w_, wn_;  // scratch rows
};

}  // namespace reckon::compensate
