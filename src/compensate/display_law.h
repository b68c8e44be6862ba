#pragma once
// What the predictive display draws (thesis eq. 4.14-4.15, Appendix C.4.2).
//
//   theta_pred_display = theta_B + theta_pred - theta_D               (4.14)
//
// theta_B is the boresight reference, theta_D the delayed (telemetered)
// pitch, theta_pred the predictor's pitch. The difference theta_pred -
// theta_D (eq. 4.15) goes through the washout (eq. 4.16-4.17) when one is
// fitted, so that the predicted bar returns to the boresight in steady
// state; the displayed value is theta_B + washout(theta_pred - theta_D).
//
// Trim (Appendix C.4.2): the predictor works on perturbations. Trim values of
// the telemetered states and of the stick, recorded in a trim shot at the
// start of a run, are subtracted before the predictor (Delta alpha, Delta q,
// Delta x_s), and theta_0 (boresight to horizon at the trim shot) is added
// back to the predicted pitch.
#include <optional>

#include "compensate/washout.h"
#include "lti/delayed_system.h"
#include "lti/state_space.h"

namespace reckon::compensate {

struct Trim {
  lti::Vector measured;  // trim values of the telemetered signals (same order)
  double stick = 0.0;    // trim stick
  double theta0_rad = 0.0;
};

// Delta values for the predictor: measured - trim.measured and stick -
// trim.stick, written into preallocated outputs (no allocation).
// InputError if the sizes differ.
void subtract_trim(const Trim& trim, const lti::Vector& measured, double stick, lti::Vector& delta_measured,
                   double& delta_stick);

class DisplayLaw {
 public:
  explicit DisplayLaw(double boresight_rad = 0.0, std::optional<Washout> washout = std::nullopt, double dt_s = 0.0);
  // Eq. 4.14 (no washout) or theta_B + washout(theta_pred - theta_D).
  double step(double theta_pred_rad, double theta_delayed_rad);
  // Steady state for a constant pair: the washout has settled (output 0)
  // on theta_pred - theta_D.
  void reset(double theta_pred_rad = 0.0, double theta_delayed_rad = 0.0);
  double boresight_rad() const { return boresight_; }
  bool has_washout() const { return washout_.has_value(); }

 private:
  double boresight_;
  std::optional<DiscreteWashout> washout_;
};

// The linear face of the display law with a washout W (eq. 4.14-4.17): the
// pilot sees theta_D + W (theta_pred - theta_D) = (1 - W) theta_D + W theta_pred,
// theta_pred = `predicted` (the predictor's pilot_view) and theta_D the plant
// seen additional_delay_s later.
lti::DelayedSystem washed_out_view(const lti::DelayedSystem& predicted, const lti::StateSpace& plant, double additional_delay_s,
                                   const Washout& washout);

}  // namespace reckon::compensate
