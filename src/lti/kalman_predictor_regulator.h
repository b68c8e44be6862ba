#pragma once
// A regulator that sees its plant through a delay (the structure of the
// Optimal Control Model pilot, Kleinman, Baron & Levison; thesis 2.4.3):
// a steady-state Kalman filter estimates the delayed state, a predictor
// brings the estimate forward across the delay, an LQ gain acts on it, and
// the command reaches the plant through a first-order lag. hq designs one
// (hq::ocm_pilot), sim steps it (sim::OcmPilotDynamics): this is the one
// type both use.
//
// With chi the internal model (A, B):
//   observes   y(t) = C_y chi(t - tau) + v_y
//   estimates  p ~ chi(t - tau):  p' = A p + B nu(t - tau) + L (y - C_y p)
//   predicts   chi_hat = e^{A tau} p + int_{t-tau}^t e^{A(t-s)} B nu(s) ds
//   commands   nu = -K chi_hat                      (nu = L_u u_c)
//   moves      u' = -L_u u + nu + L_u v_m           (lag, motor noise)
// v_y and v_m are white with intensities V (E v(t) v(t+s) = V delta(s)).
#include "lti/state_space.h"

namespace reckon::lti {

struct KalmanPredictorRegulator {
  Matrix A;    // n x n, the internal model with the lag on u
  Matrix B;    // n x 1, where nu enters (u_dot)
  Matrix C_y;  // 2 x n, observations (the OCM's [e, e_dot])
  Matrix L;    // n x 2, steady-state Kalman gain
  Matrix K;    // 1 x n, regulator gain (zero on u: that part is the lag L_u)
  int u_index = 0;                        // the lagged output's state in chi
  double neuromuscular_rate_rad_s = 0.0;  // L_u, the lag's rate
  double delay_s = 0.0;                   // tau, the observation delay
  double observation_noise[2] = {0, 0};   // V_y per observation channel
  double motor_noise = 0.0;               // V_m on the lagged command
};

}  // namespace reckon::lti
