#include "lti/time_response.h"

#include <cmath>

#include "common/error.h"
#include "lti/analysis.h"
#include "lti/matrix_exponential.h"

namespace reckon::lti {

namespace {
void require_time_grid(const std::vector<double>& t) {
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || t[k] < 0)
      throw InputError("t_s[" + std::to_string(k) + "]", format_number(t[k]), "times must be finite and >= 0");
    if (k > 0 && t[k] < t[k - 1])
      throw InputError("t_s[" + std::to_string(k) + "]", format_number(t[k]), "times must be non-decreasing");
  }
}

void require_delay(double d) {
  if (!std::isfinite(d) || d < 0) throw InputError("delay_s", format_number(d), "must be finite and >= 0");
}

void require_input(const StateSpace& sys, int input) {
  if (input < 0 || input >= sys.n_inputs()) throw InputError("input", std::to_string(input), "no such input");
}
}  // namespace

namespace {
// y(t_k) for each grid time, zero before the total delay; response(te)
// gives the output column te seconds after the (delayed) input.
template <class Response>
Matrix sample_after_delay(const StateSpace& sys, const std::vector<double>& t, double extra_delay_s, int input,
                          Response response) {
  require_time_grid(t);
  require_delay(extra_delay_s);
  require_input(sys, input);
  const double tau = sys.delay_s() + extra_delay_s;
  Matrix y = Matrix::Zero(sys.n_outputs(), static_cast<Eigen::Index>(t.size()));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double te = t[k] - tau;
    if (te >= 0) y.col(static_cast<Eigen::Index>(k)) = response(te);
  }
  return y;
}
}  // namespace

Matrix step_response(const StateSpace& sys, const std::vector<double>& t, double extra_delay_s, int input) {
  // Exact: x(te) = integral_0^te e^{As} ds B, through Van Loan, each time
  // independently so no error accumulates along the grid.
  return sample_after_delay(sys, t, extra_delay_s, input, [&](double te) -> Vector {
    return sys.C() * van_loan(sys.A(), sys.B().col(input), te).gamma + sys.D().col(input);
  });
}

Matrix impulse_response(const StateSpace& sys, const std::vector<double>& t, double extra_delay_s, int input) {
  return sample_after_delay(sys, t, extra_delay_s, input,
                            [&](double te) -> Vector { return sys.C() * expm(sys.A() * te) * sys.B().col(input); });
}

Matrix lsim(const StateSpace& sys, const Matrix& u, const std::vector<double>& t, const Vector& x0) {
  require_time_grid(t);
  const auto n = sys.n_states(), m = sys.n_inputs();
  if (u.rows() != m || u.cols() != static_cast<Eigen::Index>(t.size()))
    throw InputError("u", std::to_string(u.rows()) + "x" + std::to_string(u.cols()),
                     "must be inputs x times (" + std::to_string(m) + "x" + std::to_string(t.size()) + ")");
  if (x0.size() != n) throw InputError("x0", std::to_string(x0.size()) + " entries", "must have one entry per state");
  require_finite(u, "u");
  if (sys.delay_s() != 0.0) throw InputError("delay_s", format_number(sys.delay_s()), "lsim takes a delay-free system; shift the input instead");
  // First-order hold between grid points (Octave's lsim default): with
  // M = [[A, B, 0], [0, 0, I/h], [0, 0, 0]] h, e^M = [[Phi, G0, G1], ...],
  // x_{k+1} = Phi x_k + (G0 - G1) u_k + G1 u_{k+1}.
  Matrix y(sys.n_outputs(), u.cols());
  Vector x = x0;
  for (Eigen::Index k = 0; k < u.cols(); ++k) {
    y.col(k) = sys.C() * x + sys.D() * u.col(k);
    if (k + 1 == u.cols()) break;
    const double h = t[k + 1] - t[k];
    if (h == 0.0) continue;
    Matrix M = Matrix::Zero(n + 2 * m, n + 2 * m);
    M.topLeftCorner(n, n) = sys.A() * h;
    M.block(0, n, n, m) = sys.B() * h;
    M.block(n, n + m, m, m) = Matrix::Identity(m, m);
    const Matrix E = expm(M);
    const Matrix Phi = E.topLeftCorner(n, n), G0 = E.block(0, n, n, m), G1 = E.block(0, n + m, n, m);
    x = Phi * x + (G0 - G1) * u.col(k) + G1 * u.col(k + 1);
  }
  return y;
}

double effective_delay_s(const StateSpace& sys_in, double extra_delay_s, int output, int input) {
  require_delay(extra_delay_s);
  const StateSpace sys = sys_in.siso(output, input);
  if (sys.D()(0, 0) != 0.0)
    throw InputError("D", format_number(sys.D()(0, 0)), "a step response with a jump at t = 0 has no maximum-slope tangent");
  // Slope of the step response is the impulse response C e^{At} B. Search
  // its maximum over a horizon set by the slowest nonzero mode.
  const Eigen::VectorXcd p = poles(sys);
  double slowest = 0.0, fastest = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double a = std::abs(p(i));
    if (a > 1e-9) {
      slowest = slowest == 0.0 ? a : std::min(slowest, a);
      fastest = std::max(fastest, a);
    }
  }
  if (slowest == 0.0) slowest = fastest = 1.0;
  const double horizon = 40.0 / slowest;
  const Vector b = sys.B().col(0);
  const Matrix c = sys.C();
  auto slope = [&](double t) { return (c * expm(sys.A() * t) * b)(0); };
  auto value = [&](double t) { return (c * van_loan(sys.A(), b, t).gamma)(0); };
  constexpr int kGrid = 4000;
  // Sign: the tangent of a falling response works the same way.
  double best_t = 0, best = 0;
  const double dt = horizon / kGrid;
  for (int k = 1; k <= kGrid; ++k) {
    const double s = std::abs(slope(k * dt));
    if (s > best) {
      best = s;
      best_t = k * dt;
    }
  }
  if (!(best > 0)) throw NumericalError("effective delay: the step response has no slope");
  // Golden-section refinement of the maximum of |slope| around the best point.
  double lo = std::max(0.0, best_t - dt), hi = std::min(horizon, best_t + dt);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 100 && hi - lo > 1e-13 * std::max(1.0, hi); ++it) {
    const double a = hi - g * (hi - lo), bb = lo + g * (hi - lo);
    if (std::abs(slope(a)) > std::abs(slope(bb)))
      hi = bb;
    else
      lo = a;
  }
  const double ts = 0.5 * (lo + hi);
  // Tangent at ts crosses the initial value 0 at ts - y(ts)/y'(ts); when the
  // steepest point is at the horizon (an integrator), this is the limit of
  // the asymptote's intercept, converged to round-off at 40 time constants.
  return ts - value(ts) / slope(ts) + sys.delay_s() + extra_delay_s;
}

}  // namespace reckon::lti
