#pragma once
// The perturbed predictor models of the robustness studies (thesis Sections
// 3.3.3.1-3.3.3.2, Tables D.4-D.5): the predictor is built from a perturbed
// model and compensates the true aircraft.
//
//   literal factors omega_sp, zeta_sp, T_theta2, K_theta by +/- fraction
//     (0.5 in Section 3.3.3.1), through airframe::equivalent_derivatives;
//   Cm_alpha, Cm_q, Cm_delta_e by +/- fraction (0.2, Table D.4), one at a
//     time and in Table D.4's eight sign combinations, through the
//     dimensional derivatives (aircraft given by stability derivatives).
//
// The wrong compensated delay (Table D.5) needs no model. The criteria
// (hq's Bandwidth and Neal-Smith) are applied where hq and compensate are
// both visible: apps/reckon/design_sensitivity.h.
#include <string>
#include <utility>
#include <vector>

#include "airframe/aircraft.h"
#include "lti/state_space.h"

namespace reckon::compensate {

struct PerturbedModel {
  std::string parameter;  // "omega_sp", "Cm_q", "Cm_alpha,Cm_q,Cm_delta_e", ...
  std::vector<double> factors;     // multiplier per name in `parameter` (comma-separated)
  airframe::Aircraft aircraft;     // the perturbed aircraft
  lti::StateSpace model;           // the predictor's model: aircraft.pilot_model()
};

// 2 entries per parameter (1 - f, 1 + f), in the order omega_sp, zeta_sp,
// T_theta2, K_theta. InputError for a fraction outside (0, 1).
std::vector<PerturbedModel> literal_factor_perturbations(const airframe::Aircraft& ac, double fraction);
// 2 entries per parameter, Cm_alpha, Cm_q, Cm_delta_e. Empty when the
// aircraft is not given by stability derivatives.
std::vector<PerturbedModel> derivative_perturbations(const airframe::Aircraft& ac, double fraction);
// One perturbation given by its fractions (a session's Table D.4 point:
// {"Cm_alpha": -0.2, "Cm_q": -0.2, "Cm_delta_e": 0.2}); absent names are 0.
// InputError naming "perturbation.NAME" for another name or a fraction
// outside (-1, 1), and "perturbation" when the aircraft is not given by
// stability derivatives.
PerturbedModel moment_derivative_perturbation(const airframe::Aircraft& ac,
                                              const std::vector<std::pair<std::string, double>>& fractions);
// Table D.4: all eight sign combinations of (Cm_alpha, Cm_q, Cm_delta_e)
// +/- fraction, the 2^3 factorial the flight test flew. Empty as above.
std::vector<PerturbedModel> table_d4_perturbations(const airframe::Aircraft& ac, double fraction);

}  // namespace reckon::compensate
