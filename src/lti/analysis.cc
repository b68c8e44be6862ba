#include "lti/analysis.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/frequency_response.h"

namespace reckon::lti {

Eigen::VectorXcd poles(const StateSpace& sys) {
  if (sys.n_states() == 0) return {};
  return Eigen::EigenSolver<Matrix>(sys.A(), false).eigenvalues();
}

Eigen::VectorXcd zeros(const StateSpace& sys_in, int output, int input) {
  const StateSpace sys = sys_in.siso(output, input);
  const auto n = sys.n_states();
  if (n == 0) return {};
  // With B = 0 or C = 0 the channel is the constant D: no finite zeros (and
  // Eigen's RealQZ does not return on the all-zero pencil this gives).
  if (sys.B().isZero(0.0) || sys.C().isZero(0.0)) return {};
  // Finite generalised eigenvalues of the Rosenbrock pencil
  // [[A, B], [C, D]] - s [[I, 0], [0, 0]].
  Matrix M(n + 1, n + 1), N = Matrix::Zero(n + 1, n + 1);
  M << sys.A(), sys.B(), sys.C(), sys.D();
  N.topLeftCorner(n, n) = Matrix::Identity(n, n);
  Eigen::GeneralizedEigenSolver<Matrix> ges(M, N, false);
  if (ges.info() != Eigen::Success) throw NumericalError("lti::zeros: the QZ iteration did not converge");
  const Eigen::VectorXcd alphas = ges.alphas();
  const Vector betas = ges.betas();
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  std::vector<std::complex<double>> finite;
  for (Eigen::Index i = 0; i < alphas.size(); ++i)
    if (std::abs(betas(i)) > 1e-10 * std::abs(alphas(i)) && std::abs(betas(i)) > 1e-14 * scale)
      finite.push_back(alphas(i) / betas(i));
  // A zero of the whole channel (C = 0 and D = 0) has no finite zeros to
  // report; its response is identically zero.
  Eigen::VectorXcd z(static_cast<Eigen::Index>(finite.size()));
  for (std::size_t i = 0; i < finite.size(); ++i) z(static_cast<Eigen::Index>(i)) = finite[i];
  return z;
}

bool identically_zero(const StateSpace& sys) {
  if (sys.D().size() > 0 && sys.D()(0, 0) != 0.0) return false;
  if (sys.n_states() == 0) return true;
  const double c_norm = sys.C().row(0).norm();
  Vector v = sys.B().col(0);
  for (int k = 0; k < sys.n_states(); ++k) {
    const double m = (sys.C().row(0) * v)(0, 0);
    if (!std::isfinite(m) || !std::isfinite(v.norm())) return false;  // overflow: not provably zero
    if (std::abs(m) > 1e-13 * c_norm * v.norm()) return false;
    v = sys.A() * v;
  }
  return true;
}

std::vector<Mode> damp(const StateSpace& sys) {
  std::vector<Mode> out;
  const Eigen::VectorXcd p = poles(sys);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double wn = std::abs(p(i));
    const double zeta = wn > 0 ? -p(i).real() / wn : -1.0;
    out.push_back({p(i), wn, zeta});
  }
  return out;
}

namespace {
// Refines a sign change of f between a and b (log-frequency bisection).
template <class F>
double bisect_log(F f, double a, double b) {
  double fa = f(a);
  for (int k = 0; k < 200 && b / a > 1 + 1e-14; ++k) {
    const double m = std::sqrt(a * b);
    const double fm = f(m);
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return std::sqrt(a * b);
}
}  // namespace

Margins margins(const DelayedSystem& loop, double w_min, double w_max) {
  if (!(w_min > 0) || !(w_max > w_min)) throw InputError("w_range", format_number(w_min) + ".." + format_number(w_max), "need 0 < w_min < w_max");
  constexpr int kGrid = 4000;
  std::vector<double> w(kGrid);
  for (int k = 0; k < kGrid; ++k) w[k] = w_min * std::pow(w_max / w_min, static_cast<double>(k) / (kGrid - 1));
  const Bode b = loop.bode(w);
  auto mag_db = [&](double x) { return 20 * std::log10(std::abs(loop.response(x))); };
  // The continued phase at one frequency (exact for one path; tracked from
  // low frequency for several).
  auto phase_deg = [&](double x) { return loop.bode({x}).phase_deg[0]; };
  Margins m;
  for (int k = 1; k < kGrid; ++k) {
    // Gain crossover: |L| = 1.
    if ((b.mag_db[k - 1] > 0) != (b.mag_db[k] > 0)) {
      const double wc = bisect_log(mag_db, w[k - 1], w[k]);
      double pm = std::fmod(phase_deg(wc) + 180.0, 360.0);
      if (pm > 180) pm -= 360;
      if (pm < -180) pm += 360;
      if (!m.phase_margin_deg || std::abs(pm) < std::abs(*m.phase_margin_deg)) {
        m.phase_margin_deg = pm;
        m.gain_crossover_rad_s = wc;
      }
    }
    // Phase crossover: phase = -180 (mod 360).
    const double p0 = b.phase_deg[k - 1], p1 = b.phase_deg[k];
    const double lo = std::min(p0, p1), hi = std::max(p0, p1);
    // One grid step may cross -180 (mod 360) a few times; a delay so large
    // that it turns the phase by more than kMaxTurns turns between two of
    // the 4000 points (or makes it non-finite) cannot be resolved.
    constexpr double kMaxTurns = 10.0;
    if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo > 360.0 * kMaxTurns)
      throw NumericalError("lti::margins: the phase turns by more than " + format_number(kMaxTurns) +
                           " revolutions between grid points near " + format_number(w[k]) +
                           " rad/s (a delay too large to resolve)");
    for (double target = std::ceil((lo - 180.0) / 360.0) * 360.0 + 180.0; target <= hi; target += 360.0) {
      if (std::fmod(std::abs(target), 360.0) != 180.0) continue;
      const double wp = bisect_log([&](double x) { return phase_deg(x) - target; }, w[k - 1], w[k]);
      const double gm = -mag_db(wp);
      if (!m.gain_margin_db || std::abs(gm) < std::abs(*m.gain_margin_db)) {
        m.gain_margin_db = gm;
        m.phase_crossover_rad_s = wp;
      }
    }
  }
  return m;
}

Margins margins(const StateSpace& loop, double extra_delay_s, double w_min, double w_max, int output, int input) {
  return margins(DelayedSystem(loop.siso(output, input), extra_delay_s), w_min, w_max);
}

}  // namespace reckon::lti
