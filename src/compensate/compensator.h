#pragma once
// One compensator, two faces (DESIGN.md, "the one idea"):
//   pilot_view()  its linear model for the frequency-domain criteria: the
//                 transfer from the pilot's output u to what he sees
//                 (thesis Figures 3.15, 3.44, 3.66), a sum of delayed paths;
//   discretise()  the same design stepping at a fixed frame for batch
//                 simulation and the real-time station.
// Build one from text with parse_compensator_spec() (spec.h).
#include <memory>
#include <string>

#include "common/error.h"
#include "lti/delayed_system.h"
#include "lti/state_space.h"

namespace reckon::compensate {

// One frame of telemetry at the ground station, trim removed (display_law.h):
// the pilot's current stick and the delayed aircraft states.
struct StationFrame {
  double stick = 0.0;              // stick units, pilot's sign (aft +)
  double alpha_delayed_rad = 0.0;
  double q_delayed_rad_s = 0.0;
  double theta_delayed_rad = 0.0;  // theta_D
  // False when no new telemetry arrived since the last frame (a dropout):
  // the state fields are then stale and a predictor holds its last good
  // state instead of reading them (issue 7 item 7).
  bool fresh = true;
};

class DiscreteCompensator {
 public:
  virtual ~DiscreteCompensator() = default;
  // The pitch the pilot is shown (rad, relative to the trim horizon): the
  // predicted pitch, or theta_D + washout(theta_pred - theta_D) with a
  // washout. The station draws it at theta_B + (shown - theta_D), eq. 4.14.
  virtual double step(const StationFrame& frame) = 0;
  virtual void reset() = 0;

  // Run-time prediction horizon, for a predictor that follows the measured
  // link delay (issue 7 item 8). allow_horizon_changes() prepares (and
  // allocates) for horizons 0..max_horizon_s; set_horizon_s() then changes
  // tau without allocation, giving the predictor a design for tau would
  // have. Compensators whose horizon is fixed at design (lead/lag, velocity
  // predictor, none) refuse with InputError.
  virtual bool horizon_adjustable() const { return false; }
  virtual void allow_horizon_changes(double max_horizon_s) {
    throw InputError("horizon", format_number(max_horizon_s), "this compensator's horizon is fixed at design (only predictor, observer and kalman can follow the link delay)");
  }
  virtual void set_horizon_s(double tau_s) {
    throw InputError("horizon", format_number(tau_s), "this compensator's horizon is fixed at design (only predictor, observer and kalman can follow the link delay)");
  }
};

class Compensator {
 public:
  virtual ~Compensator() = default;
  // The canonical spec text (spec.h grammar), every default filled in.
  virtual std::string spec() const = 0;
  // What the pilot sees per unit of his output when `plant` (stick -> theta,
  // pilot's sign, its own baseline delay kept, e.g. Aircraft::pilot_model())
  // is seen additional_delay_s later. With `delay=auto` (the default) the
  // compensator compensates additional_delay_s.
  virtual lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double additional_delay_s) const = 0;
  // The discrete face at frame dt_s for a loop with additional_delay_s.
  // InputError when the design needs states the station does not receive
  // (anything but alpha, q, theta).
  virtual std::unique_ptr<DiscreteCompensator> discretise(double dt_s, double additional_delay_s) const = 0;
  // The delay this compensator compensates for a loop with additional_delay_s.
  virtual double compensated_delay_s(double additional_delay_s) const = 0;
};

}  // namespace reckon::compensate
