#pragma once
// The Optimal Control Model of the pilot (Kleinman, Baron & Levison; thesis
// 2.4.3, eq. 2.18-2.20; criteria.md 5) for a single-axis compensatory
// pitch-tracking task, and the Bacon-Schmidt measures read from its pilot
// (thesis 2.4.5, 3.1.1).
//
// Task: the command c is white noise through a second-order Butterworth
// coloring filter of bandwidth omega_w, scaled to unit variance; the pilot
// sees e = c - theta and its rate, each with observation noise of intensity
// pi rho_y E[y_i^2], delayed by tau; a Kalman filter estimates the delayed
// state, a predictor brings it forward across tau, LQ gains on
// J = E{e^2 + g udot^2} act on it (g chosen so that the neuromuscular lag is
// tau_N), motor noise pi rho_u E[u_c^2] is added. The plant's own transport
// delay enters the pilot's internal model as an order-`pade_order` Pade
// approximant; the pilot-vehicle loop for crossover and phase margin uses
// the exact-delay plant response.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lti/delayed_system.h"
#include "lti/kalman_predictor_regulator.h"

namespace reckon::hq {

struct OcmOptions {
  double observation_delay_s = 0.2;   // tau, lumped pilot delay [uncertain, criteria.md 5.1]
  double observation_noise_ratio = 0.01;  // rho_y, -20 dB [thesis 2.4.3]
  double motor_noise_ratio = 0.003;       // rho_u, about -25 dB [thesis 2.4.3]
  double neuromuscular_lag_s = 0.1;       // tau_N [thesis 2.4.3]
  double forcing_bandwidth_rad_s = 1.0;   // omega_w [uncertain: not given by the thesis]
  int pade_order = 2;                     // the plant delay in the pilot's internal model (as the MOCM, thesis 2.4.4)
  int max_iterations = 200;
  double tolerance = 1e-6;  // relative change of the noise intensities
};

struct OcmResult {
  double cost_J = 0.0;        // E{e^2 + g udot^2} at convergence (sigma_c = 1)
  double rms_error = 0.0;     // sqrt(E[e^2]), units of the command (sigma_c = 1)
  double rms_control = 0.0;   // sqrt(E[u^2]), stick units per unit command
  double control_rate_weight = 0.0;  // g
  double neuromuscular_lag_s = 0.0;  // achieved 1/L_u
  int iterations = 0;
  double hqr = 0.0;  // eq. 2.20 with sigma_c the RMS command (= 1)
  std::optional<double> crossover_rad_s;   // |Y_p Y_c| = 1, lowest
  std::optional<double> phase_margin_deg;  // there
  // Bacon-Schmidt (thesis 2.4.5): closed-loop resonance of Y_p Y_c/(1 + Y_p Y_c)
  // and the pilot's phase compensation at crossover (phase of Y_p with his
  // delay tau removed), graded on the Neal-Smith chart ('old' set).
  std::optional<double> bacon_schmidt_resonance_db;
  std::optional<double> bacon_schmidt_compensation_deg;
  std::optional<int> bacon_schmidt_level;
  std::vector<std::pair<std::string, std::string>> reasons;
};

// Throws InputError for an unstable plant or non-positive parameters, and
// NumericalError when the noise iteration does not converge.
OcmResult ocm(const lti::DelayedSystem& sys, const OcmOptions& opts = {});

// The converged OCM pilot as matrices a time-domain simulation can step
// (sim's `ocm` pilot): lti::KalmanPredictorRegulator with chi the pilot's
// internal model (plant with its delay as a Pade approximant, command filter
// c, c_dot, stick u), observations y = [e, e_dot](t - tau) + v_y, nu = L_u u_c.
// The noise intensities are for a command of unit variance (they scale with
// its variance). Units: e in the model's output (rad for an aircraft's
// pilot_model()), u in stick units.
struct OcmPilot {
  lti::KalmanPredictorRegulator regulator;
  OcmResult result;  // ocm() for the same system and options (the same solution)
};
OcmPilot ocm_pilot(const lti::DelayedSystem& sys, const OcmOptions& opts = {});

}  // namespace reckon::hq
