#pragma once
// Poles, zeros, natural frequency and damping, gain and phase margins.
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "lti/state_space.h"

namespace reckon::lti {

Eigen::VectorXcd poles(const StateSpace& sys);
// Transmission zeros of one channel (generalised eigenvalues of the Rosenbrock
// system matrix), finite ones only.
Eigen::VectorXcd zeros(const StateSpace& sys, int output = 0, int input = 0);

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
// Loop-transfer margins of one channel with the exact delay; the smallest
// margins over all crossings in [w_min, w_max] (roots refined by bisection).
Margins margins(const StateSpace& loop, double extra_delay_s = 0.0, double w_min = 1e-3,
                double w_max = 1e3, int output = 0, int input = 0);

}  // namespace reckon::lti
