#include "airframe/gust.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "common/limits.h"

namespace reckon::airframe {

namespace {
Eigen::Index state_index(const lti::StateSpace& model, const std::string& name, const std::string& field) {
  for (int i = 0; i < model.n_states(); ++i)
    if (model.states[static_cast<std::size_t>(i)].name == name) return i;
  std::string known;
  for (const auto& s : model.states) known += (known.empty() ? "" : ", ") + s.name;
  throw InputError(field, name, "the model has no such state (states: " + known + ")");
}
}  // namespace

lti::Matrix gust_alpha_input(const Aircraft& ac, const lti::StateSpace& model, const std::string& field) {
  const auto& d = ac.derivatives;
  const Eigen::Index ia = state_index(model, "alpha", field), iq = state_index(model, "q", field);
  const double za = d.Z_alpha_m_s2 / d.u0_m_s;  // as the short period's A (eq. 4.6)
  lti::Matrix Bg = lti::Matrix::Zero(model.n_states(), 1);
  Bg(ia, 0) = za;
  Bg(iq, 0) = d.M_alpha_per_s2 + d.M_alpha_dot_per_s * za;
  return Bg;
}

lti::Matrix gust_input(const Aircraft& ac, const lti::StateSpace& model, const std::string& field) {
  const double u0 = ac.derivatives.u0_m_s;
  if (!(u0 > 0)) throw InputError("u0_m_s", format_number(u0), "must be > 0 for the gust input");
  return gust_alpha_input(ac, model, field) / u0;
}

std::string to_string(GustShape s) { return s == GustShape::ramp ? "ramp" : "bump"; }

GustShape gust_shape_from_string(const std::string& field, const std::string& s) {
  if (s == "bump") return GustShape::bump;
  if (s == "ramp") return GustShape::ramp;
  throw InputError(field, s, "must be bump or ramp");
}

void GustSpec::validate() const {
  // A gust may blow either way; its size has the documented bound.
  if (!std::isfinite(peak_m_s)) throw InputError("gust.peak", format_number(peak_m_s), "must be finite");
  check_range("gust.peak", std::fabs(peak_m_s), limits::gust_m_s);
  check_range("gust.omega_rad_s", omega_rad_s, limits::frequency_rad_s);
  check_range("gust.start_s", start_s, {0, limits::duration_s.hi, false, "s", "within one pass"});
  if (!(start_s >= 0) || !std::isfinite(start_s)) throw InputError("gust.start_s", format_number(start_s), "must be >= 0");
  if (!(omega_rad_s > 0) || !std::isfinite(omega_rad_s))
    throw InputError("gust.omega_rad_s", format_number(omega_rad_s), "must be > 0");
}

double GustSpec::value(double t) const {
  if (peak_m_s == 0.0 || t <= start_s) return 0.0;
  const double x = omega_rad_s * (t - start_s);
  if (shape == GustShape::ramp) return x >= std::numbers::pi ? peak_m_s : 0.5 * peak_m_s * (1 - std::cos(x));
  return x >= 2 * std::numbers::pi ? 0.0 : 0.5 * peak_m_s * (1 - std::cos(x));
}

}  // namespace reckon::airframe
