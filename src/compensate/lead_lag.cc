#include "compensate/lead_lag.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "lti/discretise.h"

namespace reckon::compensate {

namespace {
constexpr double kPi = std::numbers::pi;

void require_positive(const std::string& field, double v) {
  if (!std::isfinite(v) || v <= 0) throw InputError(field, format_number(v), "must be finite and > 0");
}
}  // namespace

std::string to_string(LeadLagMethod m) { return m == LeadLagMethod::crane ? "crane" : "franklin-powell"; }

LeadLagMethod parse_lead_lag_method(const std::string& field, const std::string& text) {
  if (text == "crane") return LeadLagMethod::crane;
  if (text == "franklin-powell" || text == "fp") return LeadLagMethod::franklin_powell;
  throw InputError(field, text, "must be crane or franklin-powell (fp)");
}

LeadLag::LeadLag(const LeadLagOptions& o) : options_(o) {
  require_positive("wc", o.omega_c_rad_s);
  require_positive("pole_limit", o.pole_limit_rad_s);
  if (!std::isfinite(o.delay_s) || o.delay_s < 0) throw InputError("delay", format_number(o.delay_s), "must be finite and >= 0");
  const double w = o.omega_c_rad_s;
  const double lead = w * o.delay_s;  // eq. 2.22 / 3.4
  const std::string lead_text = format_number(o.delay_s) + " s at " + format_number(w) + " rad/s";
  if (o.method == LeadLagMethod::crane) {
    // Eq. 2.23 with the zero at omega_c: atan(omega_c T_n) = pi/4.
    T_n_ = 1.0 / w;
    const double rest = kPi / 4.0 - lead;
    if (rest <= 0)
      throw InputError("delay", format_number(o.delay_s),
                       "needs " + format_number(lead * 180 / kPi) + " deg of lead at " + format_number(w) +
                           " rad/s; a Crane stage with its zero at omega_c gives less than 45 deg (pole in the right half plane)");
    T_d_ = std::tan(rest) / w;
    K_d_ = std::sqrt(1.0 + std::pow(w * T_d_, 2)) / std::sqrt(2.0);  // eq. 2.24
  } else {
    if (lead >= kPi / 2)
      throw InputError("delay", format_number(o.delay_s),
                       "needs " + format_number(lead * 180 / kPi) + " deg of lead; one lead stage gives less than 90 deg");
    const double s = std::sin(lead);
    const double alpha = (1 - s) / (1 + s);  // eq. 3.2
    T_n_ = 1.0 / (w * std::sqrt(alpha));      // eq. 3.3
    T_d_ = alpha * T_n_;
    K_d_ = std::sqrt(alpha);
  }
  if (1.0 / T_d_ > o.pole_limit_rad_s * (1 + 1e-12))
    throw InputError("delay", format_number(o.delay_s),
                     "compensating " + lead_text + " puts the " + to_string(o.method) + " pole at s = " +
                         format_number(-1.0 / T_d_) + ", beyond the pole limit s = -" + format_number(o.pole_limit_rad_s) +
                         "; one lead/lag stage cannot give that lead");
  if (o.K_d) {
    if (!std::isfinite(*o.K_d) || *o.K_d == 0) throw InputError("kd", format_number(*o.K_d), "must be finite and non-zero");
    K_d_ = *o.K_d;
  }
}

lti::StateSpace LeadLag::state_space() const {
  // K (T_n s + 1)/(T_d s + 1) = K T_n/T_d + K (1 - T_n/T_d)/(T_d s + 1)
  lti::Matrix A(1, 1), B(1, 1), C(1, 1), D(1, 1);
  A(0, 0) = -1.0 / T_d_;
  B(0, 0) = 1.0 / T_d_;
  C(0, 0) = K_d_ * (1.0 - T_n_ / T_d_);
  D(0, 0) = K_d_ * T_n_ / T_d_;
  lti::StateSpace s(A, B, C, D);
  s.name = "leadlag-" + to_string(options_.method);
  return s;
}

double LeadLag::phase_rad(double w) const { return std::atan(w * T_n_) - std::atan(w * T_d_) + (K_d_ < 0 ? kPi : 0.0); }

double LeadLag::gain(double w) const {
  return std::abs(K_d_) * std::sqrt(1 + std::pow(w * T_n_, 2)) / std::sqrt(1 + std::pow(w * T_d_, 2));
}

lti::DelayedSystem LeadLag::pilot_view(const lti::StateSpace& plant, double additional_delay_s) const {
  return lti::DelayedSystem(plant, additional_delay_s).after(state_space());
}

DiscreteLeadLag::DiscreteLeadLag(const LeadLag& design, double dt_s) {
  const auto d = lti::c2d_zoh(design.state_space(), dt_s);
  ad_ = d.Ad(0, 0);
  bd_ = d.Bd(0, 0);
  c_ = d.Cd(0, 0);
  d_ = d.Dd(0, 0);
}

double DiscreteLeadLag::step(double u) {
  const double y = c_ * x_ + d_ * u;
  x_ = ad_ * x_ + bd_ * u;
  return y;
}

void DiscreteLeadLag::reset(double u) { x_ = bd_ * u / (1.0 - ad_); }

}  // namespace reckon::compensate
