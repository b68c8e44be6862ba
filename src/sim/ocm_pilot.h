#pragma once
// The Optimal Control Model pilot with remnant, in the time domain (issue 5
// item 3; thesis 2.4.3, eq. 2.18-2.19; Kleinman, Baron & Levison). sim does
// not include hq: the model arrives as lti::KalmanPredictorRegulator, the
// type hq::ocm_pilot() designs (passed through by apps/reckon/sim_pilots.cc).
//
// With chi the pilot's internal model (A, B), the pilot
//   observes   y = [e, e_dot](t - tau) + v_y
//   estimates  p ~ chi(t - tau):  p' = A p + B nu(t - tau) + L (y - C_y p)
//   predicts   chi_hat = e^{A tau} p + int_{t-tau}^t e^{A(t-s)} B nu(s) ds
//   commands   nu = -K chi_hat
//   moves      u' = -L_u u + nu + L_u v_m            (neuromuscular lag)
// Stepped exactly as w = p - z(t - tau), z' = A z + B nu (z: the internal
// model driven by his own commands): then chi_hat = z + e^{A tau} w and
//   w' = (A - L C_y) w + L (y - C_y z(t - tau)),
// which needs only the two signals C_y z delayed by tau, not a history of nu.
// Everything is ZOH-discretised at the stick period (the stick is held).
//
// e is the displayed error (rad); e_dot is its backward difference over
// `rate_window_s` (one display frame by default: a held display has no
// other rate to perceive).
//
// Remnant: v_y (two channels) and v_m are continuous white noises of
// intensity V (E v(t) v(t+s) = V delta(s)). Sampled and held over the stick
// period dt, a white process of intensity V is a sequence of independent
// samples of variance V/dt (the held sample has the same integral effect,
// V dt = (V/dt) dt^2, on everything it drives). The intensities are scaled by
// the command variance (the OCM's noise is proportional to signal variance;
// hq solves it for a unit command).
#include <cstdint>
#include <memory>

#include "lti/kalman_predictor_regulator.h"
#include "sim/delay_line.h"
#include "sim/random.h"
#include "sim/types.h"

namespace reckon::sim {

// The converged OCM pilot: V_y per unit command variance (rad^2 s,
// rad^2/s), V_u likewise (stick^2 s). InputError naming "pilot.ocm.*" when
// the matrices are inconsistent or the rates not positive.
void validate_ocm_pilot(const lti::KalmanPredictorRegulator& m);

class OcmPilotDynamics {
 public:
  OcmPilotDynamics() = default;
  // dt_s: stick period; command_rms_rad scales the remnant intensities;
  // remnant = false flies the pilot noise-free (his filter still assumes it).
  OcmPilotDynamics(std::shared_ptr<const lti::KalmanPredictorRegulator> model, double dt_s, double rate_window_s,
                   double command_rms_rad, bool remnant);
  void reset(std::uint64_t remnant_seed);
  // Stick (before the travel limit) from the error shown now.
  double step(double error_rad);
  int n_states() const { return n_; }
  // Per-sample standard deviations of the remnant: e, e_dot, motor.
  double sigma_e() const { return sig_[0]; }
  double sigma_e_dot() const { return sig_[1]; }
  double sigma_motor() const { return sig_[2]; }

  // For tests: the noise drawn at the last step (e, e_dot, motor).
  const double* last_noise() const { return noise_; }

 private:
  std::shared_ptr<const lti::KalmanPredictorRegulator> model_;
  int n_ = 0;
  double dt_ = 0, window_ = 0, tau_ = 0, a_u_ = 0;
  double sig_[3] = {0, 0, 0};
  MatX Az_, Aw_, Phi_;
  VecX Bz_, K_, Cy0_, Cy1_;
  MatX Bw_;  // n x 2 (capacity kMaxStates columns)
  VecX z_, w_, tmp_, chi_;
  double u_ = 0;
  long long k_ = 0;
  DelayLine e_line_, cz0_line_, cz1_line_;
  Rng rng_;
  double noise_[3] = {0, 0, 0};
};

}  // namespace reckon::sim
