#pragma once
// Robustness studies of the state predictor (thesis Sections 3.3.3.1-3.3.3.2,
// Tables D.4-D.5): the predictor is built from a perturbed model, or for a
// wrong delay, and compensates the true aircraft.
//
//   literal factors omega_sp, zeta_sp, T_theta2, K_theta by +/- fraction
//     (0.5 in Section 3.3.3.1), through airframe::equivalent_derivatives;
//   Cm_alpha, Cm_q, Cm_delta_e by +/- fraction (0.2, Table D.4), through
//     the dimensional derivatives (aircraft given by stability derivatives);
//   the compensated delay by +/- fraction (0.33, Table D.5).
//
// loop_metrics() reads the pitch Bandwidth quantities of a loop (omega_180,
// omega_BW_phase, tau_p of eq. 2.14) by its own phase walk, so compensate
// does not depend on hq; the `reckon design sensitivity` command reports
// them with the phase error against the delay-free loop.
#include <optional>
#include <string>
#include <vector>

#include "airframe/aircraft.h"
#include "lti/delayed_system.h"

namespace reckon::compensate {

struct PerturbedModel {
  std::string parameter;  // "omega_sp", "Cm_q", "delay", ...
  double factor = 1.0;    // multiplier applied
  lti::StateSpace model;  // the predictor's model (pilot_model of the perturbed aircraft)
};

// 2 entries per parameter (1 - f, 1 + f), literal factors then Cm's.
std::vector<PerturbedModel> literal_factor_perturbations(const airframe::Aircraft& ac, double fraction);
// Empty when the aircraft is not given by stability derivatives.
std::vector<PerturbedModel> derivative_perturbations(const airframe::Aircraft& ac, double fraction);

struct LoopMetrics {
  std::optional<double> omega_180_rad_s;
  std::optional<double> omega_bw_phase_rad_s;
  std::optional<double> tau_p_s;
};
// Phase walked on a log grid from 0.01 to 100 rad/s (400 points per decade).
LoopMetrics loop_metrics(const lti::DelayedSystem& loop);

// Largest |phase(loop) - phase(reference)| (deg) on [w_lo, w_hi], 50 points.
double max_phase_error_deg(const lti::DelayedSystem& loop, const lti::DelayedSystem& reference, double w_lo, double w_hi);

}  // namespace reckon::compensate
