#pragma once
// An aircraft as the rest of reckon sees it: the bare-airframe short period,
// the control system between stick and elevator, and the pilot-facing model
// that every handling-qualities criterion uses.
//
// Sign conventions
//   Body axes (derivatives.h): positive elevator delta_e is trailing edge
//   DOWN, so theta/delta_e has a NEGATIVE gain for a conventional aircraft.
//   Pilot's sign: the stick input x_s is positive AFT (pull), which commands
//   trailing-edge-up elevator, delta_e_cmd = -K_G x_s. pilot_model() is
//   therefore theta per aft stick with a POSITIVE gain. K_theta in
//   LiteralFactors is quoted in the pilot's sign too (literal_factors.h).
#include <optional>
#include <string>
#include <vector>

#include "airframe/blocks.h"
#include "airframe/derivatives.h"
#include "airframe/input_sign.h"
#include "airframe/literal_factors.h"
#include "lti/state_space.h"

namespace reckon::airframe {

// A flight-control mode (F-8 DFBW: Pitch Direct, SAS, ISAS).
struct ControlMode {
  std::string name;  // e.g. "sas"
  std::string description;
  std::vector<Block> prefilters;  // stick command side, before the loop
  std::optional<PitchRateFeedback> pitch_rate_feedback;
};

// How the airframe was specified in its file.
enum class AirframeSource { stability_derivatives, dimensional_derivatives, literal_factors };

struct Aircraft {
  std::string name;
  std::string description;
  std::string reference;  // where the numbers come from

  AirframeSource source = AirframeSource::dimensional_derivatives;
  DimensionalDerivatives derivatives;  // always set (equivalent ones for literal factors)
  std::optional<NondimensionalDerivatives> stability_derivatives;
  std::optional<LiteralFactors> given_literal_factors;  // when source == literal_factors
  std::optional<MassProperties> mass_properties;        // when source == stability_derivatives
  std::optional<Geometry> geometry;                     // when source == stability_derivatives
  FlightCondition flight_condition;  // airspeed always; dynamic pressure 0 when not given

  double delay_s = 0.0;                // baseline system delay, always in the loop
  // Half-width of the elevator dead zone: |delta_e| <= this gives no
  // aerodynamic response (0.25 deg for the UAV, thesis 4.2.1; read as a
  // Simulink-style dead zone from -0.25 to +0.25 deg).
  double elevator_deadband_rad = 0.0;
  double elevator_limit_rad = 0.0;     // symmetric travel limit, |delta_e| <= limit
  double stick_gain = 1.0;             // K_G: rad of elevator per unit of stick, > 0
  std::string stick_unit = "1";        // unit of the stick input x_s

  // The convention of the file's elevator derivatives (or K_theta) and
  // whether the reader negated them: derivatives are stored here in body
  // axes and K_theta in the pilot's sign whatever the file used.
  InputSign input_sign;

  std::vector<Block> actuators;  // elevator command -> elevator, in signal order
  std::vector<ControlMode> modes;
  std::string mode;  // name of the active mode; empty when `modes` is empty

  // Eq. 4.4-4.9: x = [alpha, q], u = delta_e (rad, body sign), y = q.
  lti::StateSpace short_period() const;
  // Elevator command (rad, body sign) -> theta (rad): actuators, the bare
  // airframe [alpha, q, theta] and the active mode's pitch-rate feedback.
  // No prefilter, no stick gain, no delay. States start alpha, q, theta.
  lti::StateSpace pitch_model() const;
  // Stick (stick_unit, positive aft) -> theta (rad), pilot's sign: -K_G,
  // prefilters, then pitch_model(); delay_s = the baseline delay. The model
  // every criterion uses. States start alpha, q, theta.
  lti::StateSpace pilot_model() const;
  // Of the bare airframe (eq. A.2, A.3, A.13, A.14).
  LiteralFactors literal_factors() const;

  const ControlMode* active_mode() const;  // nullptr when there are no modes
  // A copy with another mode active; InputError listing the known modes.
  Aircraft with_mode(const std::string& mode_name) const;
  std::vector<std::string> mode_names() const;

  // Throws InputError naming the field for any non-physical value.
  void validate() const;
};

}  // namespace reckon::airframe
