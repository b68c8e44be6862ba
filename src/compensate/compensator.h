#pragma once
// One compensator, two faces (DESIGN.md, "the one idea"):
//   pilot_view()  its linear model for the frequency-domain criteria: the
//                 transfer from the pilot's output u to what he sees
//                 (thesis Figures 3.15, 3.44, 3.66), a sum of delayed paths;
//   discretise()  the same design stepping at a fixed frame for batch
//                 simulation and the real-time station.
// Build one from a typed spec with make_compensator() (factory.h), or from
// text with parse_compensator_spec() (spec.h).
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
  // True while the link monitor declares the link lost; copied into the
  // output for the display (the compensator itself treats the frame as stale
  // when `fresh` is false).
  bool link_lost = false;
};

// What one station frame shows (eq. 4.14-4.15): the delayed pitch, the
// prediction before the washout, and what the pilot is shown after it.
struct DisplayOutput {
  double theta_D_rad = 0.0;      // the delayed pitch of the frame (frame.theta_delayed_rad)
  double theta_pred_rad = 0.0;   // predicted pitch before the washout (theta_D when nothing is predicted)
  double theta_shown_rad = 0.0;  // what the pilot is shown, after the washout: the old step() value
  double horizon_s = 0.0;        // prediction horizon in use (0 when nothing is predicted)
  bool stale = false;            // the frame carried no fresh telemetry; the predictor held its state
  bool link_lost = false;        // copied from the frame
};

class DiscreteCompensator {
 public:
  virtual ~DiscreteCompensator() = default;
  // One frame. theta_shown_rad is the pitch the pilot is shown (rad,
  // relative to the trim horizon): the predicted pitch, or theta_D +
  // washout(theta_pred - theta_D) with a washout. The station draws it at
  // theta_B + (shown - theta_D), eq. 4.14. Lead/lag and tf:/ss: blocks
  // filter the displayed pitch: their theta_pred is the filtered pitch and
  // their horizon 0 (they shape, they do not predict over a horizon).
  virtual DisplayOutput step(const StationFrame& frame) = 0;
  // Starts at steady state for `trim_frame` (trim removed, display_law.h):
  // as if the aircraft had held those states and the stick that value
  // forever. Estimators start at the estimate of that steady state, filters
  // at their steady state for that input, so a station starting at trim
  // shows the frame's pitch with no start-up transient.
  virtual void reset(const StationFrame& trim_frame) = 0;
  // reset() is reset at the all-zero frame (the trim state itself).
  void reset() { reset(StationFrame{}); }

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
