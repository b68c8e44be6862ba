#include "hq/ocm.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <numbers>

#include "common/error.h"
#include "hq/factored_response.h"
#include "hq/grid_maximum.h"
#include "hq/neal_smith_levels.h"
#include "hq/response_walk.h"
#include "hq/root_finding.h"
#include "lti/lyapunov.h"
#include "lti/matrix_exponential.h"
#include "lti/minimal_realisation.h"
#include "lti/riccati.h"

namespace reckon::hq {

namespace {

using lti::Matrix;
using lti::Vector;
using cd = std::complex<double>;
using CMatrix = Eigen::MatrixXcd;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;
// TB01PD's rank tolerance for the internal model's minimal realisation: the
// Section 5.5 Kalman views' duplicated filter modes are found from 1e-10
// (the UAV at 0.1 s), none of the catalogue's own modes before 1e-6.
constexpr double kMinimalTol = 1e-8;

// integral_0^h e^{As} W e^{A's} ds over one step by Van Loan (1978).
Matrix van_loan_step(const Matrix& A, const Matrix& W, double h) {
  const Eigen::Index n = A.rows();
  Matrix M = Matrix::Zero(2 * n, 2 * n);
  M.topLeftCorner(n, n) = -A;
  M.topRightCorner(n, n) = W;
  M.bottomRightCorner(n, n) = A.transpose();
  const Matrix F = lti::expm(M * h);
  const Matrix out = F.bottomRightCorner(n, n).transpose() * F.topRightCorner(n, n);
  return 0.5 * (out + out.transpose());
}

// integral_0^tau e^{As} W e^{A's} ds. Van Loan's block carries e^{-A tau},
// so its absolute round-off grows as eps e^{r tau}, r the fastest stable
// decay rate of A: negligible for the catalogue aircraft (r tau < 8), but a
// Kalman filter's pole near -280 rad/s in a compensated pilot view gives
// e^{56} over 0.2 s and an indefinite "covariance". Then the interval is
// halved k times until r h <= kVanLoanRate and the steps are doubled back,
// Q(2h) = e^{Ah} Q(h) e^{A'h} + Q(h).
constexpr double kVanLoanRate = 8.0;
Matrix covariance_integral(const Matrix& A, const Matrix& W, double tau) {
  const double rate = A.rows() ? std::max(0.0, -A.eigenvalues().real().minCoeff()) * tau : 0.0;
  int k = 0;
  if (rate > kVanLoanRate) k = static_cast<int>(std::ceil(std::log2(rate / kVanLoanRate)));
  if (k == 0) return van_loan_step(A, W, tau);
  const double h = tau / std::ldexp(1.0, k);
  Matrix Q = van_loan_step(A, W, h);
  Matrix E = lti::expm(A * h);
  for (int i = 0; i < k; ++i) {
    Q = E * Q * E.transpose() + Q;
    Q = 0.5 * (Q + Q.transpose());
    E = E * E;
  }
  return Q;
}

struct Model;
Eigen::Index n_chi(const Model& m);

struct Model {
  Matrix A0, B0, E, Ce, Cy;
  int n_plant = 0;
  int iu = 0;  // index of u in chi
};

Eigen::Index n_chi(const Model& m) { return m.A0.rows(); }

// The converged OCM: model, gains, Kalman filter, covariances, noise.
struct Solution {
  Model m;
  Matrix K, Kx, Ae, Acl, Phi, Lk, X, Xhat, Etau;
  Vector Vy;
  double Vu = 0, Lu = 0, g = 0, achieved_lag_s = 0;
  int iterations = 0;
};

Solution solve(const lti::DelayedSystem& sys, const OcmOptions& o) {
  require_nonzero_response(sys);
  if (!sys.is_stable(true))
    throw InputError("model", "unstable", "the OCM pilot is undefined for a plant with right-half-plane poles");
  auto positive = [](const char* field, double v) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(field, format_number(v), "must be positive");
  };
  positive("observation_delay_s", o.observation_delay_s);
  positive("observation_noise_ratio", o.observation_noise_ratio);
  positive("motor_noise_ratio", o.motor_noise_ratio);
  positive("neuromuscular_lag_s", o.neuromuscular_lag_s);
  positive("forcing_bandwidth_rad_s", o.forcing_bandwidth_rad_s);

  // chi = [plant (Pade delay), c, c_dot, u]; input udot; noise into the filter.
  // The controlled element as the pilot's internal model: a minimal
  // realisation. A compensated loop's pilot view is a sum of delayed paths
  // (a predictor's undelayed C Gamma u beside the delayed plant, a Kalman
  // filter's path beside the plant's) that share poles, so its assembled
  // state space carries duplicated modes that the stick cannot reach or the
  // display does not show; at a duplicated free integrator the LQ and Kalman
  // Riccati problems have no stabilising solution. Removing such modes
  // leaves the transfer function, and so the OCM, unchanged.
  const lti::StateSpace full = sys.pade_state_space(o.pade_order);
  const lti::StateSpace reduced = lti::minimal_realisation(full, kMinimalTol);
  // Kept as assembled when already minimal (the catalogue aircraft), so
  // their results do not move with TB01PD's change of basis.
  const lti::StateSpace& p = reduced.n_states() < full.n_states() ? reduced : full;
  Model m;
  m.n_plant = p.n_states();
  const int n = m.n_plant + 3;
  m.iu = n - 1;
  const double ww = o.forcing_bandwidth_rad_s;
  m.A0 = Matrix::Zero(n, n);
  m.A0.topLeftCorner(m.n_plant, m.n_plant) = p.A();
  m.A0.block(0, m.iu, m.n_plant, 1) = p.B();
  m.A0(m.n_plant, m.n_plant + 1) = 1.0;
  m.A0(m.n_plant + 1, m.n_plant) = -ww * ww;
  m.A0(m.n_plant + 1, m.n_plant + 1) = -std::sqrt(2.0) * ww;
  m.B0 = Matrix::Zero(n, 1);
  m.B0(m.iu, 0) = 1.0;
  // Unit-intensity white noise through ww^2/(s^2 + sqrt2 ww s + ww^2) has
  // variance ww/(2 sqrt2): scale for sigma_c = 1.
  m.E = Matrix::Zero(n, 1);
  m.E(m.n_plant + 1, 0) = ww * ww * std::sqrt(2.0 * std::sqrt(2.0) / ww);
  m.Ce = Matrix::Zero(1, n);
  m.Ce.block(0, 0, 1, m.n_plant) = -p.C();
  m.Ce(0, m.n_plant) = 1.0;
  m.Ce(0, m.iu) = -p.D()(0, 0);
  m.Cy = Matrix::Zero(2, n);
  m.Cy.row(0) = m.Ce;
  m.Cy.row(1) = m.Ce * m.A0;

  // Control-rate weight g: the LQ gain on u gives the neuromuscular lag 1/L_u.
  const Matrix Q = m.Ce.transpose() * m.Ce;
  // Memoised: the bracket's lower end and Brent's answer are asked for again.
  std::map<double, Matrix> gains;
  auto gain_for = [&](double log10_g) -> Matrix {
    auto it = gains.find(log10_g);
    if (it == gains.end())
      it = gains.emplace(log10_g, lti::lqr(m.A0, m.B0, Q, Matrix::Constant(1, 1, std::pow(10.0, log10_g))).K).first;
    return it->second;
  };
  const double target_lu = 1.0 / o.neuromuscular_lag_s;
  // Bracket g in [1e-14, 1e8]. Near-cheap control on a larger internal model
  // (a compensated loop's) can defeat SB02OD's conditioning at 1e-14: raise
  // the lower end a decade at a time until the LQ problem solves there (a
  // strictly proper catalogue plant solves at 1e-14, so its bracket and
  // result are unchanged).
  double lo = -14.0;
  const double hi = 8.0;
  for (;; lo += 1.0) {
    try {
      gain_for(lo);
      break;
    } catch (const NumericalError&) {
      if (lo + 1.0 >= -2.0) throw;
    }
  }
  const double log_g = brent_root([&](double lg) { return std::log(gain_for(lg)(0, m.iu) / target_lu); }, lo, hi, 1e-10);
  const double g = std::pow(10.0, log_g);
  const Matrix K = gain_for(log_g);
  const double Lu = K(0, m.iu);
  const double achieved_lag_s = 1.0 / Lu;
  // The neuromuscular lag acts on the true u: tau_N udot + u = u_c + v_m,
  // u_c = -K_x x_hat / L_u (Kleinman, Baron & Levison). The pilot's internal
  // model and predictor therefore run on A_e = A0 - B0 L_u e_u', with the
  // known input L_u u_c = -K_x chi_hat.
  Matrix Kx = K;
  Kx(0, m.iu) = 0.0;
  Matrix Ae = m.A0;
  Ae(m.iu, m.iu) -= Lu;
  const Matrix Acl = Ae - m.B0 * Kx;  // = A0 - B0 K

  const double tau = o.observation_delay_s;
  const Matrix Phi = lti::expm(Ae * tau);
  const Matrix hu = -Kx / Lu;  // u_c

  // Noise intensities scaled by the signal variances, iterated to convergence.
  Vector Vy(2);
  Vy << kPi * o.observation_noise_ratio, kPi * o.observation_noise_ratio * ww * ww;
  double Vu = kPi * o.motor_noise_ratio * 0.01;
  Matrix X, Xhat, Lk, Etau_last;
  const Matrix reg = 1e-12 * Matrix::Identity(n, n);
  bool converged = false;
  int iterations = 0;
  for (int it = 1; it <= o.max_iterations; ++it) {
    const Matrix W = m.E * m.E.transpose() + m.B0 * m.B0.transpose() * (Lu * Lu * Vu) + reg;
    const lti::KalmanResult kf = lti::kalman_continuous(Ae, Matrix::Identity(n, n), m.Cy, W, Matrix(Vy.asDiagonal()));
    Lk = kf.L;
    const Matrix Etau = Phi * kf.P * Phi.transpose() + covariance_integral(Ae, W, tau);
    Xhat = lti::lyapunov_continuous(Acl, Phi * Lk * Matrix(Vy.asDiagonal()) * Lk.transpose() * Phi.transpose());
    X = Xhat + Etau;
    Etau_last = Etau;
    const Matrix Ey = m.Cy * X * m.Cy.transpose();
    Vector Vy_new(2);
    Vy_new << kPi * o.observation_noise_ratio * Ey(0, 0), kPi * o.observation_noise_ratio * Ey(1, 1);
    const double Vu_new = kPi * o.motor_noise_ratio * (hu * Xhat * hu.transpose())(0, 0);
    const double change = std::max({std::abs(Vy_new(0) / Vy(0) - 1), std::abs(Vy_new(1) / Vy(1) - 1), std::abs(Vu_new / Vu - 1)});
    Vy = Vy_new;
    Vu = Vu_new;
    iterations = it;
    if (change < o.tolerance) {
      converged = true;
      break;
    }
  }
  if (!converged)
    throw NumericalError("OCM noise iteration did not converge in " + std::to_string(o.max_iterations) + " iterations");

  Solution sol;
  sol.m = m;
  sol.K = K;
  sol.Kx = Kx;
  sol.Ae = Ae;
  sol.Acl = Acl;
  sol.Phi = Phi;
  sol.Lk = Lk;
  sol.X = X;
  sol.Xhat = Xhat;
  sol.Etau = Etau_last;
  sol.Vy = Vy;
  sol.Vu = Vu;
  sol.Lu = Lu;
  sol.g = g;
  sol.achieved_lag_s = achieved_lag_s;
  sol.iterations = iterations;
  return sol;
}

// The criterion's numbers from a converged solution: cost, RMS, HQR,
// crossover and the Bacon-Schmidt measures.
OcmResult analyse(const lti::DelayedSystem& sys, const OcmOptions& o, const Solution& sol) {
  OcmResult r;
  auto why = [&r](const std::string& key, const std::string& text) { r.reasons.emplace_back(key, text); };
  const Model& m = sol.m;
  const Matrix &K = sol.K, &Kx = sol.Kx, &Ae = sol.Ae, &Phi = sol.Phi, &Lk = sol.Lk, &X = sol.X, &Xhat = sol.Xhat,
               &Etau_last = sol.Etau;
  const double Lu = sol.Lu, tau = o.observation_delay_s, ww = o.forcing_bandwidth_rad_s;
  r.control_rate_weight = sol.g;
  r.neuromuscular_lag_s = sol.achieved_lag_s;
  r.iterations = sol.iterations;
  const double e2 = (m.Ce * X * m.Ce.transpose())(0, 0);
  // udot = -K_x chi_hat - L_u u without the motor noise; u = u_hat + error.
  const double udot2 = (K * Xhat * K.transpose())(0, 0) + Lu * Lu * Etau_last(m.iu, m.iu);
  r.cost_J = e2 + r.control_rate_weight * udot2;
  r.rms_error = std::sqrt(e2);
  r.rms_control = std::sqrt(X(m.iu, m.iu));
  r.hqr = 5.5 + 3.7 * (std::log10(r.cost_J / 1.0) - std::log10(ww * ww));  // eq. 2.20, sigma_c = 1

  // The pilot's describing function e -> u (Kleinman's filter + predictor),
  // nu = L_u u_c: nu/y = -K_x M L_k e^{-s tau} / (1 + K_x M B0 e^{-s tau} + K_x F),
  // u = nu/(s + L_u), M = Phi (sI - A_e + L_k C_y)^{-1},
  // F = (sI - A_e)^{-1} (I - e^{-s tau} Phi) B0.
  // The same as five SISO rational functions, each factored once
  // (factored_response.h), so a frequency costs arithmetic:
  //   K_x M B0 = a(s), K_x M L_k = [n0(s), n1(s)] with M = Phi (sI - A_c)^{-1},
  //   A_c = A_e - L_k C_y; K_x F = f1(s) - e^{-s tau} f2(s) with
  //   f1 = K_x (sI - A_e)^{-1} B0, f2 = K_x (sI - A_e)^{-1} Phi B0.
  const Matrix Ac = Ae - Lk * m.Cy;
  const Matrix KxPhi = Kx * Phi;
  Matrix through_ac(n_chi(m), 3), through_ae(n_chi(m), 2);
  through_ac << m.B0, Lk.col(0), Lk.col(1);
  through_ae << m.B0, Phi * m.B0;
  const FactoredColumns fac(Ac, through_ac, KxPhi), fae(Ae, through_ae, Kx);
  auto pilot = [&](double w) -> cd {
    cd a[3], f[2];
    fac(w, a);
    fae(w, f);
    const cd s(0, w);
    const cd d = std::polar(1.0, -w * tau);
    const cd den = 1.0 + a[0] * d + f[0] - d * f[1];
    const cd num = -(a[1] + a[2] * s) * d;  // per [e, e_dot]
    return num / den / (s + Lu);
  };
  const FactoredResponse plant(sys);
  auto loop = [&](double w) { return pilot(w) * plant(w); };

  const double w_lo = 1e-3;
  double anchor = std::arg(loop(w_lo)) * kDeg;
  if (anchor > 0) anchor -= 360.0;
  ResponseWalk walk(loop, w_lo, anchor, max_path_delay_s(sys) + tau);
  while (walk.last().w_rad_s < 1e3) {
    const ResponseSample a = walk.last();
    walk.step();
    const ResponseSample& b = walk.last();
    if (a.mag_db >= 0 && b.mag_db < 0) {
      const double wc = refine_crossing(walk, a, b, [](const ResponseSample& x) { return x.mag_db; });
      r.crossover_rad_s = wc;
      r.phase_margin_deg = 180.0 + walk.at(a, wc).phase_deg;
      break;
    }
  }
  if (!r.crossover_rad_s) {
    for (const char* key : {"crossover_rad_s", "phase_margin_deg", "bacon_schmidt_resonance_db",
                            "bacon_schmidt_compensation_deg", "bacon_schmidt_level"})
      why(key, "the pilot-vehicle loop gain never crosses 0 dB");
    return r;
  }
  // Bacon-Schmidt measures.
  const double wc = *r.crossover_rad_s;
  // The peak on the 1.002-ratio grid, found by grid_maximum (every 8th
  // point, then the points around each coarse peak).
  std::vector<double> grid;
  for (double w = 1e-2 * wc; w <= 30 * wc; w *= 1.002) grid.push_back(w);
  auto closed_db = [&](std::size_t i) {
    const cd l = loop(grid[i]);
    return 20 * std::log10(std::abs(l / (1.0 + l)));
  };
  const double peak = grid.empty() ? -std::numeric_limits<double>::infinity() : grid_maximum(0, grid.size() - 1, 8, closed_db).second;
  r.bacon_schmidt_resonance_db = peak;
  double comp = std::arg(pilot(wc) * std::exp(cd(0, wc * tau))) * kDeg;
  r.bacon_schmidt_compensation_deg = comp;
  r.bacon_schmidt_level = neal_smith_level(neal_smith_boundaries_old(), comp, peak);
  return r;
}

}  // namespace

OcmResult ocm(const lti::DelayedSystem& sys, const OcmOptions& o) { return analyse(sys, o, solve(sys, o)); }

OcmPilot ocm_pilot(const lti::DelayedSystem& sys, const OcmOptions& o) {
  // One solution serves both the matrices and the criterion's numbers.
  const Solution sol = solve(sys, o);
  OcmPilot p;
  lti::KalmanPredictorRegulator& k = p.regulator;
  k.A = sol.Ae;
  k.B = sol.m.B0;
  k.C_y = sol.m.Cy;
  k.L = sol.Lk;
  k.K = sol.Kx;
  k.u_index = sol.m.iu;
  k.neuromuscular_rate_rad_s = sol.Lu;
  k.delay_s = o.observation_delay_s;
  k.observation_noise[0] = sol.Vy(0);
  k.observation_noise[1] = sol.Vy(1);
  k.motor_noise = sol.Vu;
  p.result = analyse(sys, o, sol);
  return p;
}

}  // namespace reckon::hq
