#pragma once
// The elevator nonlinearities as the predictor's model sees them (thesis
// Section 4.2.1 and 5.5.1): the travel limit and the 0.25 deg dead zone,
// expressed on the stick input u (delta_e_cmd = -K_G u), so that the
// predictor integrates the input the airframe actually responds to:
//
//   u_eff = deadzone(clamp(u, limit), deadband),
//   deadzone(u, d) = 0 for |u| <= d, u - d sign(u) otherwise (a Simulink
//   dead zone from -d to +d).
//
// Both are off by default (an exactly linear predictor).
#include <limits>

#include "airframe/aircraft.h"

namespace reckon::compensate {

struct InputModel {
  double deadband = 0.0;                                   // stick units, half-width
  double limit = std::numeric_limits<double>::infinity();  // stick units, |u| <= limit

  // InputError for a negative/NaN deadband or a non-positive limit.
  void validate() const;
  double apply(double u) const;
  bool is_linear() const { return deadband == 0.0 && limit == std::numeric_limits<double>::infinity(); }
};

// From an aircraft's elevator_deadband_rad / elevator_limit_rad and
// stick_gain (rad per stick unit). with_deadband / with_limits choose which.
InputModel input_model_from_aircraft(const airframe::Aircraft& ac, bool with_deadband, bool with_limits);

}  // namespace reckon::compensate
