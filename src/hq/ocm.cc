#include "hq/ocm.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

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

// The control-rate weight g whose LQ gain on u is L_u = target (the
// neuromuscular lag), as Brent's method on ln(L_u(10^lg) / target) over
// lg in [-14, 8] with SB02OD's solution at every point: the bracket's
// lower end is raised a decade at a time while SB02OD fails there (near-
// cheap control on a compensated loop's larger internal model).
std::pair<double, Matrix> control_rate_weight_brent(const Model& m, const Matrix& Q, double target_lu) {
  // Memoised: the bracket's lower end and Brent's answer are asked for again.
  std::map<double, Matrix> gains;
  auto gain_for = [&](double log10_g) -> Matrix {
    auto it = gains.find(log10_g);
    if (it == gains.end())
      it = gains.emplace(log10_g, lti::lqr(m.A0, m.B0, Q, Matrix::Constant(1, 1, std::pow(10.0, log10_g))).K).first;
    return it->second;
  };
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
  return {std::pow(10.0, log_g), gain_for(log_g)};
}

// The same root by Newton's method. The LQ loop's return difference obeys
// |1 + K (jwI - A0)^{-1} B0|^2 = 1 + |G_e(jw)|^2 / g (G_e: udot to e), and by
// Bode's integral (relative degree 1, no open-loop pole in the right half
// plane) L_u = K B0 = (1/pi) int_0^inf ln(1 + |G_e(jw)|^2 / g) dw: strictly
// decreasing in g, so the root is unique and Newton's and Brent's agree to
// their tolerances. f(lg) = ln(L_u / target) has the exact derivative
// f' = ln 10 (S'_uu - L_u) / L_u, where S' = dS/dg solves
// A_cl' S' + S' A_cl + K' K = 0 (the Riccati equation differentiated in g).
// Each step's Riccati solution is the previous step's refined by
// Newton-Kleinman (lti::lqr_newton; SB02OD where that does not converge), so
// a step costs a few Lyapunov solutions instead of a generalised Schur
// decomposition. nullopt where anything fails: then Brent's search decides.
std::optional<std::pair<double, Matrix>> control_rate_weight_newton(const Model& m, const Matrix& Q, double target_lu) {
  constexpr double kStart = -4.0;  // near the catalogue's roots (-3.6); sets the step count, not the root
  double a = -14.0, b = 8.0;       // Brent's bracket: the root is in it or Brent finds none
  double x = kStart;
  try {
    lti::LqrResult lq = lti::lqr(m.A0, m.B0, Q, Matrix::Constant(1, 1, std::pow(10.0, x)));
    for (int it = 0; it < 60; ++it) {
      const double lu = lq.K(0, m.iu);
      if (!(lu > 0) || !std::isfinite(lu)) return std::nullopt;
      const double f = std::log(lu / target_lu);
      if (f == 0) return std::pair<double, Matrix>{std::pow(10.0, x), lq.K};
      (f > 0 ? a : b) = x;
      const Matrix closed = m.A0 - m.B0 * lq.K;
      const lti::ContinuousLyapunov lyap = lti::ContinuousLyapunov::from_eigen_schur(closed.transpose());
      const Matrix KK = lq.K.transpose() * lq.K;
      const Matrix dS = lyap.solve(0.5 * (KK + KK.transpose()));
      const double df = std::log(10.0) * (dS(m.iu, m.iu) - lu) / lu;
      double next = df < 0 ? x - f / df : 0.5 * (a + b);
      if (!(next > a && next < b)) next = 0.5 * (a + b);
      if (std::abs(next - x) <= 1e-12) return std::pair<double, Matrix>{std::pow(10.0, x), lq.K};
      if (b - a <= 1e-12) return std::nullopt;
      const double g_now = std::pow(10.0, x), g_next = std::pow(10.0, next);
      const Matrix R = Matrix::Constant(1, 1, g_next);
      // Newton-Kleinman from the first-order prediction of the solution at
      // g_next (dS/dg above; dK/dg = (B0' dS/dg - K) / g), or from the
      // current one if the prediction's gain does not stabilise.
      const double dg = g_next - g_now;
      const lti::LqrResult predicted{lq.K + (dS.row(m.iu) - lq.K) * (dg / g_now), lq.S + dS * dg};
      std::optional<lti::LqrResult> refined = lti::lqr_newton(m.A0, m.B0, Q, R, predicted);
      if (!refined) refined = lti::lqr_newton(m.A0, m.B0, Q, R, lq);
      lq = refined ? std::move(*refined) : lti::lqr(m.A0, m.B0, Q, R);
      x = next;
    }
  } catch (const NumericalError&) {
  }
  return std::nullopt;
}

std::pair<double, Matrix> control_rate_weight(const Model& m, const Matrix& Q, double target_lu) {
  if (auto newton = control_rate_weight_newton(m, Q, target_lu)) return *newton;
  return control_rate_weight_brent(m, Q, target_lu);
}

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
  const double target_lu = 1.0 / o.neuromuscular_lag_s;
  const auto [g, K] = control_rate_weight(m, Q, target_lu);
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
  // W = W_c + L_u^2 V_u W_u is linear in the motor noise, and so is the
  // prediction-error integral: two Van Loan integrals serve every iteration.
  const Matrix W_c = m.E * m.E.transpose() + reg, W_u = m.B0 * m.B0.transpose();
  const Matrix Q_c = covariance_integral(Ae, W_c, tau), Q_u = covariance_integral(Ae, W_u, tau);
  // The estimate's covariance equation has the same A_cl every iteration.
  const lti::ContinuousLyapunov estimate_lyapunov(Acl);
  const Matrix I_n = Matrix::Identity(n, n);
  std::optional<lti::KalmanResult> kf;
  double last_change = std::numeric_limits<double>::infinity();
  bool converged = false;
  int iterations = 0;
  for (int it = 1; it <= o.max_iterations; ++it) {
    const Matrix W = W_c + W_u * (Lu * Lu * Vu);
    const Matrix V = Vy.asDiagonal();
    // The filter from the previous iteration's by Newton-Kleinman once the
    // intensities move by less than their size (after the first iteration's
    // jump: a few per cent and less), SB02OD otherwise.
    std::optional<lti::KalmanResult> refined;
    if (kf && last_change < 1.0) refined = lti::kalman_continuous_newton(Ae, I_n, m.Cy, W, V, *kf);
    kf = refined ? std::move(refined) : lti::kalman_continuous(Ae, I_n, m.Cy, W, V);
    Lk = kf->L;
    const Matrix Etau = Phi * kf->P * Phi.transpose() + (Q_c + Q_u * (Lu * Lu * Vu));
    Xhat = estimate_lyapunov.solve(Phi * Lk * V * Lk.transpose() * Phi.transpose());
    X = Xhat + Etau;
    Etau_last = Etau;
    const Matrix Ey = m.Cy * X * m.Cy.transpose();
    Vector Vy_new(2);
    Vy_new << kPi * o.observation_noise_ratio * Ey(0, 0), kPi * o.observation_noise_ratio * Ey(1, 1);
    const double Vu_new = kPi * o.motor_noise_ratio * (hu * Xhat * hu.transpose())(0, 0);
    const double change = std::max({std::abs(Vy_new(0) / Vy(0) - 1), std::abs(Vy_new(1) / Vy(1) - 1), std::abs(Vu_new / Vu - 1)});
    Vy = Vy_new;
    Vu = Vu_new;
    last_change = change;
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
    return num / (den * (s + Lu));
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
    return 10 * std::log10(std::norm(l) / std::norm(1.0 + l));  // |l / (1 + l)|^2 without a complex division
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
