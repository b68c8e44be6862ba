#include "compensate/compensator_spec.h"

#include <cmath>

#include "common/error.h"

namespace reckon::compensate {

namespace {

void require_positive(const char* key, double v, const char* why = "must be > 0") {
  if (!std::isfinite(v) || v <= 0) throw InputError(std::string("compensator.") + key, format_number(v), why);
}

void require_delay(const CompensatedDelay& d) {
  if (d && (!std::isfinite(*d) || *d < 0)) throw InputError("compensator.delay", format_number(*d), "must be >= 0 seconds (or auto)");
}

// Degree of a descending coefficient list, leading zeros skipped (-1: all zero).
int degree(const std::vector<double>& c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i] != 0) return static_cast<int>(c.size() - 1 - i);
  return -1;
}

std::string list_text(const std::vector<double>& c) {
  std::string s;
  for (double v : c) s += (s.empty() ? "" : ",") + format_number(v);
  return s;
}

}  // namespace

void LeadLagSpec::validate() const {
  require_positive("wc", wc_rad_s, "must be finite and > 0 (rad/s)");
  require_delay(delay_s);
  require_positive("pole_limit", pole_limit_rad_s, "must be finite and > 0 (rad/s)");
  if (kd && (!std::isfinite(*kd) || *kd == 0)) throw InputError("compensator.kd", format_number(*kd), "must be finite and non-zero");
}

void VelocitySpec::validate() const {
  require_delay(delay_s);
  require_positive("rate", rate_hz, "must be finite and > 0 (Hz)");
  require_positive("tuning", tuning_hz, "must be finite and > 0 (Hz)");
}

void ModelPredictorSpec::validate() const {
  require_delay(delay_s);
  if (washout_tau_s) require_positive("washout", *washout_tau_s, "must be > 0 seconds");
}

void ObserverSpec::validate() const {
  ModelPredictorSpec::validate();
  if (measure.size() != 1)
    throw InputError("compensator.measure", std::to_string(measure.size()) + " states",
                     "a Luenberger observer takes one measured state (use kalman for several)");
  require_positive("speed", speed, "must be finite and > 0");
}

void KalmanSpec::validate() const {
  ModelPredictorSpec::validate();
  require_positive("q", q);
  // The noise densities of the states the filter measures (eq. 5.11).
  if (uses_kalman_filter(measure))
    for (StationState s : measured_station_states(measure))
      require_positive("r", r_deg2[static_cast<std::size_t>(s)], "measurement noise densities must be > 0 (deg^2)");
}

void WashoutSpec::validate() const { require_positive("washout", tau_s, "must be > 0 seconds"); }

void TransferFunctionSpec::validate() const {
  if (num.empty()) throw InputError("compensator.num", "(none)", "needs at least one coefficient");
  if (den.empty()) throw InputError("compensator.den", "(none)", "needs at least one coefficient");
  if (degree(den) < 0) throw InputError("compensator.den", list_text(den), "must not be all zero");
  if (degree(num) > degree(den))
    throw InputError("compensator.num", list_text(num),
                     "improper block: degree " + std::to_string(degree(num)) + " above the denominator's " + std::to_string(degree(den)));
}

void StateSpaceBlockSpec::validate() const {
  if (file.empty()) throw InputError("compensator.file", "\"\"", "ss: needs a state-space JSON file");
}

void validate(const CompensatorSpec& spec) {
  std::visit([](const auto& s) { s.validate(); }, spec);
}

}  // namespace reckon::compensate
