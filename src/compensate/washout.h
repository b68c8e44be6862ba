#pragma once
// The washout filter of thesis Section 4.2.2,
//
//   theta_out/theta_in = K_B s/(s + a),  a = 1/tau             (eq. 4.16)
//   theta_out/theta_in = K_B (1 - z^-1)/(1 - A z^-1)           (eq. 4.17)
//
// with K_B = 1 (unit high-frequency gain) and A = e^{-a dt}. That pair is the
// exact zero-order-hold (step-invariant) discretisation of eq. 4.16: the
// discrete step response K_B A^k equals the continuous e^{-a t} at the
// samples.
//
// The thesis quotes A = .96754 for tau = 1 s "for a 30 hz sample rate": that
// is e^{-0.033}, i.e. the 30 Hz frame taken as 33 ms (the station's
// millisecond frame clock); e^{-1/30} would be 0.96722. thesis_frame_s()
// gives that convention: the period 1/rate truncated to whole milliseconds.
#include "lti/state_space.h"

namespace reckon::compensate {

// 1/rate truncated to whole milliseconds (30 Hz -> 0.033 s). InputError for
// a rate that is not finite and > 0 or above 1 kHz.
double thesis_frame_s(double rate_hz);

class Washout {
 public:
  // InputError for tau_s not finite and > 0, or K_B not finite.
  explicit Washout(double tau_s, double K_B = 1.0);
  double tau_s() const { return tau_s_; }
  double a_rad_s() const { return 1.0 / tau_s_; }
  double K_B() const { return K_B_; }
  // Eq. 4.16 as a one-state system.
  lti::StateSpace state_space() const;
  // Its complement 1 - K_B s/(s+a) for K_B = 1: a/(s+a).
  lti::StateSpace complement_state_space() const;
  // A of eq. 4.17 for the frame dt_s.
  double discrete_pole(double dt_s) const;

 private:
  double tau_s_, K_B_;
};

// Eq. 4.17 stepping at a fixed frame. No allocation.
class DiscreteWashout {
 public:
  DiscreteWashout(const Washout& w, double dt_s);
  double A() const { return A_; }
  double K_B() const { return K_B_; }
  double step(double theta_in);
  // Starts as if theta_in had been constant forever (output 0).
  void reset(double theta_in = 0.0);

 private:
  double A_, K_B_;
  double in_prev_ = 0.0, out_prev_ = 0.0;
};

}  // namespace reckon::compensate
