#include "compensate/display_law.h"

#include "common/error.h"
#include "lti/connect.h"

namespace reckon::compensate {

void subtract_trim(const Trim& trim, const lti::Vector& measured, double stick, lti::Vector& delta_measured,
                   double& delta_stick) {
  if (trim.measured.size() != measured.size())
    throw InputError("trim.measured", std::to_string(trim.measured.size()) + " values",
                     "must have one value per telemetered signal (" + std::to_string(measured.size()) + ")");
  // The caller preallocates its own buffer: a size mismatch is a bug, not input.
  RECKON_DEMAND(delta_measured.size() == measured.size(),
                "delta_measured must be preallocated to the measurement size (" + std::to_string(measured.size()) + ")");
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

void DisplayLaw::reset(double theta_pred, double theta_delayed) {
  if (washout_) washout_->reset(theta_pred - theta_delayed);
}

lti::DelayedSystem washed_out_view(const lti::DelayedSystem& predicted, const lti::StateSpace& plant, double additional_delay_s,
                                   const Washout& washout) {
  std::vector<lti::DelayedTerm> terms;
  for (const auto& t : predicted.terms()) terms.push_back({lti::series(t.sys, washout.state_space()), t.delay_s});
  terms.push_back({lti::series(plant, washout.complement_state_space()), additional_delay_s});
  return lti::DelayedSystem(std::move(terms));
}

}  // namespace reckon::compensate
