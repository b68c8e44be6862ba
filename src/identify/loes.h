#pragma once
// Lower-order equivalent system (LOES) and equivalent time delay (thesis
// Section 2.3.2; MIL-STD-1797A, Hodgkinson's mismatch studies): the
// short-period form
//   theta/F_s = K (s + 1/T_theta2) e^{-tau_e s} / (s (s^2 + 2 zeta_sp omega_sp s + omega_sp^2))
//   q/F_s     = K (s + 1/T_theta2) e^{-tau_e s} /    (s^2 + 2 zeta_sp omega_sp s + omega_sp^2)
// fitted to a higher-order system's frequency response with the mismatch
// cost of mismatch.h, every parameter free.
#include <string>
#include <vector>

#include "identify/mismatch.h"
#include "lti/state_space.h"

namespace reckon::identify {

enum class LoesForm { pitch_attitude, pitch_rate };  // "theta", "q"

// "theta" or "q"; InputError naming `field` otherwise.
LoesForm parse_loes_form(const std::string& text, const std::string& field = "form");
std::string to_string(LoesForm form);

struct Loes {
  double K = 1.0;  // high-frequency gain (per unit of the input, pilot's sign)
  double T_theta2_s = 1.0;
  double zeta_sp = 0.7;
  double omega_sp_rad_s = 1.0;
  double tau_e_s = 0.0;
};

// The LOES's own gain (dB) and continuous phase (deg) at w: the phase of
// each factor from its angle, so there is no 360 deg ambiguity.
FrequencyPoint loes_response(const Loes& loes, LoesForm form, double w_rad_s);

// The LOES as a state space (rational part) with tau_e as its delay.
lti::StateSpace loes_model(const Loes& loes, LoesForm form);

struct LoesOptions {
  double w_min_rad_s = 0.1;  // MIL-STD-1797A fitting range 0.1-10 rad/s
  double w_max_rad_s = 10.0;
  int points = 20;           // log-spaced
};

struct LoesFit {
  LoesForm form = LoesForm::pitch_attitude;
  Loes loes;
  double mismatch = 0.0;  // mismatch.h
  std::vector<FrequencyPoint> higher_order, lower_order;  // on the fit grid
  bool converged = false;
};

// Fits the LOES to `sys` (output 0 = theta per input 0, including the
// system's own delay; a q fit uses s theta). Many starts are tried and the
// least mismatch kept, since the cost has local minima in tau_e and
// omega_sp. InputError for a bad grid; NumericalError when no start
// converges.
LoesFit fit_loes(const lti::StateSpace& sys, LoesForm form, const LoesOptions& options = {});

}  // namespace reckon::identify
