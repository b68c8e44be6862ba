#pragma once
// Flight-control blocks between the pilot's stick and the elevator:
// prefilters and actuators (SISO transfer functions in series) and the
// pitch-rate feedback of a stability augmentation system.
#include <string>
#include <vector>

#include "lti/state_space.h"

namespace reckon::airframe {

// A named SISO block num(s)/den(s), coefficients in descending powers of s.
struct Block {
  std::string name;  // e.g. "secondary_actuator"
  lti::Vector num;
  lti::Vector den;
};

// Throws InputError (field "<prefix>.num"/".den") for an empty, non-finite,
// zero-leading or improper polynomial pair, or an unstable denominator.
void validate(const Block& b, const std::string& prefix);

// First-order lag a/(s + a) and second-order w^2/(s^2 + 2 zeta w s + w^2),
// both with unit DC gain.
Block first_order_lag(const std::string& name, double pole_rad_s);
Block second_order_lag(const std::string& name, double omega_rad_s, double zeta);

// State-space realisation with unit-tagged states. For a constant numerator
// b0/(s^n + ... + a0) the states are the output and its derivatives (for an
// actuator: the surface deflection and its rate), so limits can act on them;
// otherwise the controllable canonical form of lti::to_state_space is used.
// `signal` names the input and output (both carry the same unit).
lti::StateSpace realise(const Block& b, const lti::Signal& signal);

// SAS pitch-rate feedback, body-axis sign:
//   delta_e_cmd = delta_e_pilot + gain_s * W(s) q,   W(s) = s/(s + washout_rad_s)
// (W = 1 when washout_rad_s = 0). With M_delta_e < 0 a positive gain opposes
// the pitch rate, i.e. adds damping.
struct PitchRateFeedback {
  double gain_s = 0.0;         // rad of elevator per rad/s of pitch rate
  double washout_rad_s = 0.0;  // 0: no washout
};
void validate(const PitchRateFeedback& f, const std::string& prefix);

// The feedback path as a block with inputs [theta, q] and output
// delta_e_feedback (rad): H = [0, gain_s W(s)].
lti::StateSpace pitch_rate_feedback_block(const PitchRateFeedback& f);

// The same system with its states reordered: new state i is old state
// order[i] (a permutation similarity transform).
lti::StateSpace permute_states(const lti::StateSpace& sys, const std::vector<int>& order);

}  // namespace reckon::airframe
