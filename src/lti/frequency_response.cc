#include "lti/frequency_response.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/analysis.h"

namespace reckon::lti {

namespace {
constexpr double kPi = std::numbers::pi;

void require_frequency(double w, const char* field = "w_rad_s") {
  if (!std::isfinite(w) || w <= 0) throw InputError(field, format_number(w), "frequency must be finite and > 0");
}

void require_delay(double d) {
  if (!std::isfinite(d) || d < 0) throw InputError("delay_s", format_number(d), "must be finite and >= 0");
}

// Rational part C (jwI - A)^{-1} B + D of one channel, solved directly (no
// polynomial coefficients, which lose accuracy at high order).
std::complex<double> rational_response(const StateSpace& sys, double w, int output, int input) {
  const auto n = sys.n_states();
  std::complex<double> d = sys.D()(output, input);
  if (n == 0) return d;
  const Eigen::MatrixXcd M = std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - sys.A().cast<std::complex<double>>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(sys.B().col(input).cast<std::complex<double>>());
  return (sys.C().row(output).cast<std::complex<double>>() * x)(0) + d;
}

// Angle of (jw - r), continuous in w for w > 0: principal branch for roots
// in the left half plane, [0, 2 pi) branch for roots in the right half plane
// (the vector jw - r then stays in the left half plane and never wraps).
double root_angle(double w, std::complex<double> r) {
  const double re = -r.real(), im = w - r.imag();
  double a = std::atan2(im, re);
  if (r.real() > 0 && a < 0) a += 2 * kPi;
  return a;
}

struct RootSet {
  Eigen::VectorXcd zeros, poles;
};

RootSet roots_of(const StateSpace& sys, int output, int input) { return {zeros(sys, output, input), poles(sys)}; }

double root_phase(const RootSet& r, double w) {
  double p = 0;
  for (Eigen::Index i = 0; i < r.zeros.size(); ++i) p += root_angle(w, r.zeros(i));
  for (Eigen::Index i = 0; i < r.poles.size(); ++i) p -= root_angle(w, r.poles(i));
  return p;
}

// Lowest frequency used as the start of the unwrapping: well below every
// nonzero pole and zero, where the phase has reached its low-frequency
// asymptote.
double reference_frequency(const RootSet& r, double w_first) {
  double smallest = w_first;
  auto visit = [&](const Eigen::VectorXcd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (std::abs(v(i)) > 1e-9) smallest = std::min(smallest, std::abs(v(i)));
  };
  visit(r.zeros);
  visit(r.poles);
  return std::min(w_first, 1e-3 * smallest);
}

double wrap_to_nearest(double principal, double target) {
  return principal + 2 * kPi * std::round((target - principal) / (2 * kPi));
}

}  // namespace

std::complex<double> freq_response(const StateSpace& sys, double w, double extra_delay_s, int output, int input) {
  require_frequency(w);
  require_delay(extra_delay_s);
  const double tau = sys.delay_s() + extra_delay_s;
  return rational_response(sys, w, output, input) * std::polar(1.0, -w * tau);
}

double rational_phase_rad(const StateSpace& sys, double w, int output, int input) {
  require_frequency(w);
  const RootSet r = roots_of(sys, output, input);
  const double w0 = reference_frequency(r, w);
  const double phase0 = std::arg(rational_response(sys, w0, output, input));
  const double continued = phase0 + root_phase(r, w) - root_phase(r, w0);
  return wrap_to_nearest(std::arg(rational_response(sys, w, output, input)), continued);
}

Bode bode(const StateSpace& sys, const std::vector<double>& w, double extra_delay_s, int output, int input) {
  require_delay(extra_delay_s);
  if (w.empty()) throw InputError("w_rad_s", "[]", "need at least one frequency");
  for (std::size_t k = 0; k < w.size(); ++k) {
    require_frequency(w[k]);
    if (k > 0 && w[k] <= w[k - 1])
      throw InputError("w_rad_s[" + std::to_string(k) + "]", format_number(w[k]), "frequencies must be increasing");
  }
  if (output < 0 || output >= sys.n_outputs()) throw InputError("output", std::to_string(output), "no such output");
  if (input < 0 || input >= sys.n_inputs()) throw InputError("input", std::to_string(input), "no such input");
  const double tau = sys.delay_s() + extra_delay_s;
  const RootSet r = roots_of(sys, output, input);
  const double w0 = reference_frequency(r, w.front());
  const double phase0 = std::arg(rational_response(sys, w0, output, input));
  const double root0 = root_phase(r, w0);
  Bode out;
  out.w_rad_s = w;
  for (double wk : w) {
    const std::complex<double> g = rational_response(sys, wk, output, input);
    // The root-angle sum fixes the branch; the direct evaluation the value.
    const double rational = wrap_to_nearest(std::arg(g), phase0 + root_phase(r, wk) - root0);
    out.mag_db.push_back(20.0 * std::log10(std::abs(g)));
    out.phase_deg.push_back((rational - wk * tau) * 180.0 / kPi);
  }
  return out;
}

}  // namespace reckon::lti
