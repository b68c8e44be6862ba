#include "hq/response_walk.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "hq/factored_response.h"
#include "hq/root_finding.h"
#include "lti/analysis.h"

namespace reckon::hq {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kMaxPhaseStepDeg = 2.0;
constexpr double kMaxGainStepDb = 0.5;
constexpr double kMaxRatio = 1.05;  // the 2 deg / 0.5 dB guards bound every step; this caps flat stretches
}  // namespace

double max_path_delay_s(const lti::DelayedSystem& sys) {
  double m = 0.0;
  for (const auto& t : sys.terms()) m = std::max(m, t.sys.delay_s() + t.delay_s);
  return m;
}

double min_path_delay_s(const lti::DelayedSystem& sys) {
  double m = max_path_delay_s(sys);
  for (const auto& t : sys.terms()) m = std::min(m, t.sys.delay_s() + t.delay_s);
  return m;
}

void require_nonzero_response(const lti::DelayedSystem& sys) {
  for (const auto& t : sys.terms())
    if (!lti::identically_zero(t.sys)) return;
  throw InputError("model", "zero gain", "the response is identically zero (B, C or every Markov parameter C A^k B "
                                         "and D are zero): no criterion can be read from it");
}

ResponseWalk::ResponseWalk(Response g, double w_start_rad_s, double anchor_phase_deg, double max_delay_s)
    : g_(std::move(g)), max_delay_s_(max_delay_s) {
  RECKON_DEMAND(w_start_rad_s > 0 && std::isfinite(w_start_rad_s),
                "ResponseWalk: the start frequency must be positive, got " + format_number(w_start_rad_s));
  ResponseSample s;
  s.w_rad_s = w_start_rad_s;
  s.g = g_(w_start_rad_s);
  s.mag_db = 20.0 * std::log10(std::abs(s.g));
  s.phase_deg = anchor_phase_deg;
  if (!std::isfinite(s.g.real()) || !std::isfinite(s.g.imag()) || !std::isfinite(anchor_phase_deg))
    throw NumericalError("frequency walk: the response at " + format_number(w_start_rad_s) + " rad/s is not finite");
  samples_.push_back(s);
}

ResponseWalk::ResponseWalk(const lti::DelayedSystem& sys, double w_start_rad_s)
    : ResponseWalk([g = FactoredResponse(sys)](double w) { return g(w); }, w_start_rad_s,
                   (w_start_rad_s > 0 ? sys.bode({w_start_rad_s}).phase_deg.at(0) : 0.0), max_path_delay_s(sys)) {}

ResponseSample ResponseWalk::make(double w, const ResponseSample& from) const {
  ResponseSample s;
  s.w_rad_s = w;
  s.g = g_(w);
  // |g|^2 and g conj(from.g): the same gain and phase change as abs() and
  // arg(g / from.g) to round-off, without hypot and complex division.
  s.mag_db = 10.0 * std::log10(std::norm(s.g));
  s.phase_deg = from.phase_deg + std::arg(s.g * std::conj(from.g)) * kDeg;
  return s;
}

ResponseSample ResponseWalk::at(const ResponseSample& from, double w_rad_s) const { return make(w_rad_s, from); }

ResponseSample ResponseWalk::at(double w_rad_s) const {
  auto it = std::upper_bound(samples_.begin(), samples_.end(), w_rad_s,
                             [](double w, const ResponseSample& s) { return w < s.w_rad_s; });
  RECKON_DEMAND(it != samples_.begin(), "ResponseWalk::at: " + format_number(w_rad_s) + " rad/s is below the walked range");
  return make(w_rad_s, *(it - 1));
}

void ResponseWalk::step() {
  if (++steps_ > max_steps_)
    throw NumericalError("frequency walk did not converge: " + std::to_string(max_steps_) + " steps reached only " +
                         format_number(samples_.back().w_rad_s) + " rad/s (a delay too large for the analysed range?)");
  const ResponseSample& p = samples_.back();
  double r = ratio_;
  // The delay alone turns the phase by w (r - 1) tau per step: bound it.
  if (max_delay_s_ > 0) r = std::min(r, 1.0 + (kMaxPhaseStepDeg / kDeg) / (p.w_rad_s * max_delay_s_));
  for (int tries = 0;; ++tries) {
    ResponseSample s = make(p.w_rad_s * r, p);
    const bool ok = std::abs(s.phase_deg - p.phase_deg) <= kMaxPhaseStepDeg &&
                    std::abs(s.mag_db - p.mag_db) <= kMaxGainStepDb;
    if (!std::isfinite(s.g.real()) || !std::isfinite(s.g.imag()))
      throw NumericalError("frequency walk: the response at " + format_number(s.w_rad_s) + " rad/s is not finite");
    if (ok || tries > 60 || r - 1.0 < 1e-9) {
      if (!std::isfinite(s.mag_db)) s.mag_db = -400.0;  // an exact zero on the axis
      samples_.push_back(s);
      ratio_ = std::min(kMaxRatio, 1.0 + (r - 1.0) * 1.5);
      return;
    }
    r = 1.0 + (r - 1.0) * 0.5;
  }
}

void ResponseWalk::forget_between() {
  if (samples_.size() > 2) samples_.erase(samples_.begin() + 1, samples_.end() - 1);
}

void ResponseWalk::extend_to(double w_rad_s) {
  while (samples_.back().w_rad_s < w_rad_s) step();
}

double refine_crossing(const ResponseWalk& walk, const ResponseSample& a, const ResponseSample& b,
                       const std::function<double(const ResponseSample&)>& f) {
  // On x = ln w, to 1e-14 in x (relative 1e-14 in w).
  const double x = brent_root([&](double lnw) { return f(walk.at(a, std::exp(lnw))); }, std::log(a.w_rad_s),
                              std::log(b.w_rad_s), 1e-14);
  return std::exp(x);
}

}  // namespace reckon::hq
