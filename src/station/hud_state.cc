#include "station/hud_state.h"

#include <cmath>

#include "common/error.h"

namespace reckon::station {

void TaskBands::validate() const {
  if (!std::isfinite(desired_rad) || !(desired_rad > 0.0))
    throw InputError("bands.desired_rad", format_number(desired_rad), "must be positive and finite");
  if (!std::isfinite(adequate_rad) || !(adequate_rad >= desired_rad))
    throw InputError("bands.adequate_rad", format_number(adequate_rad),
                     "must be finite and at least bands.desired_rad (" + format_number(desired_rad) + ")");
}

TrackingScore score_tracking_error(double error_rad, const TaskBands& bands) {
  if (!std::isfinite(error_rad)) throw InputError("tracking_error_rad", format_number(error_rad), "must be finite");
  const double e = std::fabs(error_rad);
  if (e <= bands.desired_rad) return TrackingScore::desired;
  if (e <= bands.adequate_rad) return TrackingScore::adequate;
  return TrackingScore::outside;
}

void HudState::validate() const {
  const auto finite = [](const char* field, double v) {
    if (!std::isfinite(v)) throw InputError(field, format_number(v), "must be finite");
  };
  finite("theta_D_rad", theta_D_rad);
  finite("theta_T_rad", theta_T_rad);
  finite("theta_pred_display_rad", theta_pred_display_rad);
  bands.validate();
  if (inside_desired && !inside_adequate)
    throw InputError("inside_adequate", "false", "must be true when inside_desired is (the desired band lies inside the adequate one)");
}

}  // namespace reckon::station
