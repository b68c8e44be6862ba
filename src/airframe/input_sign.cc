#include "airframe/input_sign.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "common/error.h"
#include "lti/analysis.h"
#include "lti/frequency_response.h"

namespace reckon::airframe {

SignConvention parse_sign_convention(const std::string& text, const std::string& field) {
  if (text == "pilot") return SignConvention::pilot;
  if (text == "body") return SignConvention::body;
  throw InputError(field, text, "must be \"pilot\" (theta per aft stick, positive gain) or \"body\" "
                                "(positive elevator trailing edge down, negative gain)");
}

std::string to_string(SignConvention c) { return c == SignConvention::pilot ? "pilot" : "body"; }

namespace {
std::string rad_s(double w) { return format_number(w) + " rad/s"; }
}  // namespace

int low_frequency_sign(const lti::StateSpace& sys_in, const std::string& field, double band_rad_s) {
  const lti::StateSpace sys = sys_in.n_inputs() == 1 && sys_in.n_outputs() == 1 ? sys_in : sys_in.siso(0, 0);
  const std::string hint = "; state the convention in the file (\"sign\": \"pilot\" or \"body\")";
  const auto n = sys.n_states();
  const Eigen::VectorXcd z = lti::zeros(sys);
  const Eigen::VectorXcd p = n > 0 ? lti::poles(sys) : Eigen::VectorXcd();
  const double scale = std::max(1.0, sys.A().cwiseAbs().maxCoeff());
  // Net free integrators k, the lowest root off the origin, and the real
  // right-half-plane roots below the band (each reverses the sign there).
  int k = 0;
  double lowest = std::numeric_limits<double>::infinity();
  int reversals = 0;
  double lowest_reversal = 0.0;
  std::string what;
  auto visit = [&](const Eigen::VectorXcd& roots, bool zero) {
    for (Eigen::Index i = 0; i < roots.size(); ++i) {
      const std::complex<double> s = roots(i);
      if (std::abs(s) < 1e-9 * scale) {
        k += zero ? -1 : 1;
        continue;
      }
      lowest = std::min(lowest, std::abs(s));
      const bool real = std::abs(s.imag()) <= 1e-9 * std::abs(s);
      if (real && s.real() > 0 && s.real() < band_rad_s) {
        ++reversals;
        if (what.empty() || s.real() < lowest_reversal) {
          lowest_reversal = s.real();
          what = std::string(zero ? "a non-minimum-phase zero" : "an unstable real pole") + " at s = +" + rad_s(s.real());
        }
      }
    }
  };
  visit(z, true);
  visit(p, false);
  // The asymptote c = lim (jw)^k G(jw), read three decades below the lowest
  // root, where it holds to 0.1 %: c is real, so a response that is zero (or
  // round-off) shows an imaginary part as large as its real part.
  const double w0 = 1e-3 * std::min(lowest, 1.0);
  const std::complex<double> c =
      lti::freq_response(sys, w0) * std::polar(1.0, w0 * sys.delay_s()) * std::pow(std::complex<double>(0.0, w0), k);
  if (!(std::abs(c.real()) > 10.0 * std::abs(c.imag())))
    throw InputError(field, "(not given)",
                     "the response of output 1 to input 1 has no real low-frequency gain (it is zero or numerically "
                     "undetermined), so its sign cannot be decided" + hint);
  if (reversals % 2 == 1)
    throw InputError(field, "(not given)",
                     "the sign of the attitude response cannot be decided: " + what +
                         " reverses it between its low-frequency asymptote and the pilot's band (below " +
                         rad_s(band_rad_s) + ")" + hint);
  return c.real() > 0 ? 1 : -1;
}

}  // namespace reckon::airframe
