#include "link/horizon_tracker.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::link {

std::string to_string(HorizonPolicy p) {
  switch (p) {
    case HorizonPolicy::fixed: return "fixed";
    case HorizonPolicy::tracking: return "tracking";
    case HorizonPolicy::oracle: return "oracle";
  }
  return "?";
}

HorizonPolicy horizon_policy_from_string(const std::string& field, const std::string& t) {
  if (t == "fixed") return HorizonPolicy::fixed;
  if (t == "tracking") return HorizonPolicy::tracking;
  if (t == "oracle") return HorizonPolicy::oracle;
  throw InputError(field, t, "must be fixed, tracking or oracle");
}

void HorizonOptions::validate() const {
  if (!(max_horizon_s > 0 && max_horizon_s <= 10))
    throw InputError("horizon.max_horizon_s", format_number(max_horizon_s), "must be in (0, 10] s");
  if (!(fixed_horizon_s >= 0 && fixed_horizon_s <= max_horizon_s))
    throw InputError("horizon.fixed_horizon_s", format_number(fixed_horizon_s), "must be in [0, max_horizon_s]");
  auto finite = [](const char* field, double v) {
    if (!std::isfinite(v)) throw InputError(field, format_number(v), "must be finite");
  };
  finite("horizon.offset_s", offset_s);
  finite("horizon.known_latency_s", known_latency_s);
  if (!(buffered_delay_s >= 0) || !std::isfinite(buffered_delay_s))
    throw InputError("horizon.buffered_delay_s", format_number(buffered_delay_s), "must be finite and >= 0");
  if (!(gain > 0 && gain <= 1)) throw InputError("horizon.gain", format_number(gain), "must be in (0, 1]");
}

HorizonTracker::HorizonTracker(const HorizonOptions& options) : o_(options) {
  o_.validate();
  reset();
}

void HorizonTracker::reset() {
  estimator_ = LatencyEstimator(o_.gain);
  horizon_s_ = o_.fixed_horizon_s;
}

double HorizonTracker::on_latency(double latency_s) {
  estimator_.add_transit(latency_s - o_.known_latency_s);
  if (o_.policy == HorizonPolicy::fixed) return horizon_s_;
  const double tau = o_.policy == HorizonPolicy::tracking ? estimator_.smoothed_s() : estimator_.last_s();
  // A horizon is a time ahead: below 0 or past the prepared range it has no
  // meaning, so a noisy estimate is kept inside.
  horizon_s_ = std::clamp(tau + o_.buffered_delay_s + o_.offset_s, 0.0, o_.max_horizon_s);
  return horizon_s_;
}

}  // namespace reckon::link
