#pragma once
// Poles, zeros, natural frequency and damping, gain and phase margins.
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "lti/delayed_system.h"
#include "lti/state_space.h"

namespace reckon::lti {

Eigen::VectorXcd poles(const StateSpace& sys);
// Transmission zeros of one channel (generalised eigenvalues of the Rosenbrock
// system matrix), finite ones only.
Eigen::VectorXcd zeros(const StateSpace& sys, int output = 0, int input = 0);

// True when the SISO system's transfer function is identically zero: D = 0
// and every Markov parameter C A^k B, k < n, is zero (relative to
// |C| |A^k B|, so a cancelled mode's round-off counts as zero). No solver.
bool identically_zero(const StateSpace& siso);

struct Mode {
  std::complex<double> pole;
  double omega_n_rad_s;
  double zeta;  // 1 for a real stable pole, -1 for a real unstable one
};
std::vector<Mode> damp(const StateSpace& sys);

struct Margins {
  std::optional<double> gain_margin_db;     // at the phase crossover (-180 deg)
  std::optional<double> phase_crossover_rad_s;
  std::optional<double> phase_margin_deg;   // at the gain crossover (0 dB)
  std::optional<double> gain_crossover_rad_s;
};
// Loop-transfer margins with the exact delays, read on a logarithmic grid
// of [w_min, w_max] (phase continued from low frequency) and refined by
// bisection at every crossing; the smallest margins over all crossings.
// The one margins routine: a loop with several delayed paths (a pilot in
// front of a predictor's pilot view, lti/delayed_system.h) and one
// delayed rational loop alike.
Margins margins(const DelayedSystem& loop, double w_min = 1e-3, double w_max = 1e3);
// One channel of a rational loop with its own delay plus extra_delay_s.
Margins margins(const StateSpace& loop, double extra_delay_s = 0.0, double w_min = 1e-3,
                double w_max = 1e3, int output = 0, int input = 0);

}  // namespace reckon::lti
