#include "compensate/display_law.h"

#include "common/error.h"

namespace reckon::compensate {

void subtract_trim(const Trim& trim, const lti::Vector& measured, double stick, lti::Vector& delta_measured,
                   double& delta_stick) {
  if (trim.measured.size() != measured.size())
    throw InputError("trim.measured", std::to_string(trim.measured.size()) + " values",
                     "must have one value per telemetered signal (" + std::to_string(measured.size()) + ")");
  if (delta_measured.size() != measured.size())
    throw InputError("delta_measured", std::to_string(delta_measured.size()) + " values", "must be preallocated to the measurement size");
  delta_measured.noalias() = measured - trim.measured;
  delta_stick = stick - trim.stick;
}

DisplayLaw::DisplayLaw(double boresight_rad, std::optional<Washout> washout, double dt_s) : boresight_(boresight_rad) {
  if (washout) washout_.emplace(*washout, dt_s);
}

double DisplayLaw::step(double theta_pred, double theta_delayed) {
  const double diff = theta_pred - theta_delayed;  // eq. 4.15
  return boresight_ + (washout_ ? washout_->step(diff) : diff);
}

void DisplayLaw::reset() {
  if (washout_) washout_->reset(0.0);
}

}  // namespace reckon::compensate
