#pragma once
// Frequency response with the exact pure delay, G(jw) e^{-jw tau}, and phase
// unwrapped continuously from the lowest frequency given.
#include <complex>
#include <vector>

#include "lti/state_space.h"

namespace reckon::lti {

// G(jw) of one channel including the system's own delay plus extra_delay_s.
std::complex<double> freq_response(const StateSpace& sys, double w_rad_s, double extra_delay_s = 0.0,
                                   int output = 0, int input = 0);

struct Bode {
  std::vector<double> w_rad_s;
  std::vector<double> mag_db;
  std::vector<double> phase_deg;  // unwrapped, delay phase added analytically
};

// Frequencies must be positive, finite and increasing. The rational part's
// phase is unwrapped between grid points (with refinement where a step
// exceeds 90 deg) and the delay phase -w tau is added exactly, so no 360 deg
// jumps appear however large the delay.
Bode bode(const StateSpace& sys, const std::vector<double>& w_rad_s, double extra_delay_s = 0.0,
          int output = 0, int input = 0);

// Unwrapped phase (rad) of the rational part alone at w, continued from w->0+.
// Computed from pole and zero angles so it is continuous by construction.
double rational_phase_rad(const StateSpace& sys, double w_rad_s, int output = 0, int input = 0);

}  // namespace reckon::lti
