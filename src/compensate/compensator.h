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
};

class DiscreteCompensator {
 public:
  virtual ~DiscreteCompensator() = default;
  // The pitch the pilot is shown (rad, relative to the trim horizon): the
  // predicted pitch, or theta_D + washout(theta_pred - theta_D) with a
  // washout. The station draws it at theta_B + (shown - theta_D), eq. 4.14.
  virtual double step(const StationFrame& frame) = 0;
  virtual void reset() = 0;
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
