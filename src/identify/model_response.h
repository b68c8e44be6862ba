#pragma once
// The model output of output-error estimation: the short-period airframe
// with pitch attitude (eq. 4.4-4.9 with theta' = q; x = [alpha, q, theta])
// discretised exactly for an elevator held over each sample (the ZOH pair
// of zoh_exponential.h, lti::c2d_zoh's on any scalar type), started in trim
// (zero perturbation) at the first sample; the elevator enters as its
// perturbation from the first sample, and each measured output carries a
// constant bias (its trim value plus any sensor offset). An input delay tau
// (either sign: a recorded elevator that lags or leads the one the airframe
// felt) shifts the held elevator by tau; with tau = m dt + f, 0 <= f < dt,
// the exact step is
//   x_{k+1} = Phi(dt) x_k + Gamma(dt - f) u_{k-m} + Phi(dt - f) Gamma(f) u_{k-m-1}
// (samples before the first and after the last are held). f is a T, so
// automatic derivatives reach tau through Phi and Gamma; the integer shift m
// is constant between samples (the output is continuous in tau and smooth
// between multiples of dt, where its derivative is the one from above).
//
// The normal load factor n_z (airframe/short_period_terms.h: (u0/g)(q -
// alpha_dot), g, positive up) has a direct term in the elevator (Z_delta_e):
// an instantaneous sample at an elevator step is the value just after it
// (the elevator acting over [t_k, t_k+1), as `reckon simulate --csv` writes
// it), and within a sample the delayed elevator of that term is interpolated
// linearly, (1 - f/dt) u_{k-m} + (f/dt) u_{k-m-1}, so that n_z too is
// continuous in tau.
#include <algorithm>
#include <cmath>
#include <vector>

#include "airframe/derivatives.h"
#include "airframe/short_period_terms.h"
#include "identify/zoh_exponential.h"

namespace reckon::identify {

struct OutputBiases {
  double alpha_rad = 0.0, q_rad_s = 0.0, theta_rad = 0.0, nz_g = 0.0;
};

struct ModelResponse {
  std::vector<double> alpha_rad, q_rad_s, theta_rad, nz_g;
};

// One candidate model on scalar type T.
template <class T>
struct ShortPeriodCandidate {
  airframe::DimensionalTerms<T> d;
  double u0_m_s = 0.0;
  T alpha_bias, q_bias, theta_bias, nz_bias;
  T input_delay_s;
};

// Calls out(k, alpha, q, theta, nz) for every sample k (outputs with their
// biases; nz computed only when with_nz).
template <class T, class Out>
void simulate_candidate(const ShortPeriodCandidate<T>& c, const std::vector<double>& elevator_rad, double dt_s,
                        bool with_nz, Out&& out) {
  using Mat3 = SquareMatrix<T, 3>;
  using Vec3 = Eigen::Matrix<T, 3, 1>;
  const long n = static_cast<long>(elevator_rad.size());
  if (n == 0) return;
  T a[4], b[2];
  airframe::short_period_matrices(c.d, c.u0_m_s, a, b);
  Mat3 A = Mat3::Zero();
  A(0, 0) = a[0];
  A(0, 1) = a[1];
  A(1, 0) = a[2];
  A(1, 1) = a[3];
  A(2, 1) = T(1.0);  // theta' = q
  Vec3 B(b[0], b[1], T(0.0));

  const long m = static_cast<long>(std::floor(value_part(c.input_delay_s) / dt_s));
  const T f = c.input_delay_s - T(static_cast<double>(m) * dt_s);
  const ZohPair<T, 3> whole = zoh_pair<T, 3>(A, B, T(dt_s));
  const ZohPair<T, 3> rest = zoh_pair<T, 3>(A, B, T(dt_s) - f);
  const ZohPair<T, 3> first = zoh_pair<T, 3>(A, B, f);
  const Vec3 G0 = rest.gamma;
  const Vec3 G1 = rest.phi * first.gamma;
  const T w = f / dt_s;

  const double u_first = elevator_rad.front();
  auto u = [&](long j) { return elevator_rad[static_cast<std::size_t>(std::clamp(j, 0L, n - 1))] - u_first; };
  Vec3 x = Vec3::Zero();
  for (long k = 0; k < n; ++k) {
    const double u0 = u(k - m), u1 = u(k - m - 1);
    T nz = c.nz_bias;
    if (with_nz) {
      const T u_direct = (T(1.0) - w) * u0 + w * u1;
      const T alpha_dot = A(0, 0) * x(0) + A(0, 1) * x(1) + B(0) * u_direct;
      nz += airframe::normal_load_factor_g(c.u0_m_s, x(1), alpha_dot);
    }
    out(static_cast<std::size_t>(k), x(0) + c.alpha_bias, x(1) + c.q_bias, x(2) + c.theta_bias, nz);
    x = (whole.phi * x + G0 * T(u0) + G1 * T(u1)).eval();
  }
}

// elevator_rad in body axes, sampled every dt_s; nz_g filled too.
ModelResponse model_response(const airframe::DimensionalDerivatives& d, const std::vector<double>& elevator_rad,
                             double dt_s, const OutputBiases& biases = {}, double input_delay_s = 0.0);

}  // namespace reckon::identify
