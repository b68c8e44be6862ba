#pragma once
// McFarland's velocity predictor (thesis Section 2.5.2, eq. 2.25):
//
//   U_pred[n] = U[n] + b0 V[n] + b1 V[n-1] + b2 V[n-2]
//
// U a position (pitch), V its rate (pitch rate), both sampled every T = 1/rate.
// The thesis gives b0, b1, b2 only as "functions of delay, update rate and
// bandwidth" tuned with sinusoids. reckon derives them (docs/compensate.md):
// with V = s U, the predictor's response to U is
//
//   P(jw) = 1 + jw (b0 + b1 e^{-jwT} + b2 e^{-2jwT}),
//
// and we ask for three conditions:
//   (1) P(j w_t) = e^{j w_t tau}  (real part)   w sum_k b_k sin(k w T) = cos(w tau) - 1
//   (2)               (imaginary part)          w sum_k b_k cos(k w T) = sin(w tau)
//   (3) exact for a ramp (low frequency):       b0 + b1 + b2 = tau
// i.e. gain and phase of the pure lead e^{j w tau} at the tuning frequency
// w_t and the right slope at DC. Three linear equations in b0, b1, b2.
#include <array>

#include "lti/delayed_system.h"
#include "lti/state_space.h"

namespace reckon::compensate {

struct VelocityPredictorOptions {
  double delay_s = 0.0;
  double rate_hz = 30.0;
  double tuning_hz = 2.5;  // "a bandwidth of two to three hertz for high gain tasks"
};

class VelocityPredictor {
 public:
  // InputError for a negative delay, non-positive rate or tuning frequency,
  // a tuning frequency at or above Nyquist, or a singular system.
  explicit VelocityPredictor(const VelocityPredictorOptions& o);
  const VelocityPredictorOptions& options() const { return options_; }
  const std::array<double, 3>& b() const { return b_; }
  double dt_s() const { return 1.0 / options_.rate_hz; }
  // P(jw) of the sampled-rate predictor (the rate delays as exact delays).
  std::complex<double> response(double w_rad_s) const;

  // Linear face: the pilot sees U_pred built from the delayed pitch of
  // `plant` (theta output, states with q named) and its delayed rate
  // (C A x + C B u; pitch rate), the past rates one and two frames older.
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double additional_delay_s) const;

 private:
  VelocityPredictorOptions options_;
  std::array<double, 3> b_{};
};

// Discrete face: eq. 2.25 with a two-sample rate history. No allocation.
class DiscreteVelocityPredictor {
 public:
  explicit DiscreteVelocityPredictor(const VelocityPredictor& p) : b_(p.b()) {}
  double step(double position, double rate) {
    const double out = position + b_[0] * rate + b_[1] * v1_ + b_[2] * v2_;
    v2_ = v1_;
    v1_ = rate;
    return out;
  }
  void reset(double rate = 0.0) { v1_ = v2_ = rate; }

 private:
  std::array<double, 3> b_;
  double v1_ = 0.0, v2_ = 0.0;
};

}  // namespace reckon::compensate
