#pragma once
// Pilot models (issue 5 item 3). Each has a linear face (a transfer function
// with its pure delay, for margins and criteria) and a discrete face that
// steps at the stick rate on the error the display shows, theta_T -
// theta_displayed (rad), and returns the stick (stick units, positive aft).
//
//  - Neal-Smith pilot (thesis eq. 2.17 and Section 3.2.2):
//      Y_p = K_p e^{-tau s} (T_1 s + 1)/(T_2 s + 1) * p/(s + p),  p = 20 rad/s
//    the fast pole the thesis added to make the pure-lead pilot proper;
//    optionally with the MIL-STD-1797A factor (5 s + 1)/s.
//  - McRuer crossover pilot (thesis eq. 2.12):
//      Y_p = K_p e^{-tau s} (T_L s + 1)/((T_I s + 1)(T_N s + 1))
//    with K_p set so that |Y_p Y_c(j omega_c)| = 1 for the controlled
//    element Y_c (the aircraft's theta per stick).
//
// The delay is a DelayLine on the error (linear interpolation between stick
// samples); the rational part is discretised by zero-order hold at the stick
// period. The stick is limited to +/- stick_limit (its travel).
#include <string>

#include "lti/state_space.h"
#include "lti/transfer_function.h"
#include "sim/delay_line.h"
#include "sim/types.h"

namespace reckon::sim {

enum class PilotKind { neal_smith, crossover };
std::string to_string(PilotKind k);

struct PilotSpec {
  PilotKind kind = PilotKind::neal_smith;
  double delay_s = 0.3;
  double stick_limit = 1.0;
  // Neal-Smith
  double gain = 1.0;          // K_p, stick per rad of error (crossover: computed)
  double lead_s = 0.0;        // T_1 (or T_L)
  double lag_s = 0.0;         // T_2 (or T_I)
  double fast_pole_rad_s = 20.0;  // 0: none
  bool integrator = false;    // MIL-STD-1797A (5s+1)/s factor
  // Crossover
  double omega_c_rad_s = 0.0;
  double neuromuscular_s = 0.1;  // T_N
  void validate() const;
};

// The rational part of Y_p (no delay). For the crossover pilot the gain is
// K_p = 1/|Y_p,unit(j wc) Y_c(j wc)| with Y_c the controlled element.
lti::TransferFunction pilot_transfer_function(const PilotSpec& spec, const lti::StateSpace* controlled_element);
// Resolves a crossover pilot's gain into spec.gain (no-op for Neal-Smith).
PilotSpec resolve_pilot(const PilotSpec& spec, const lti::StateSpace& controlled_element);

class Pilot {
 public:
  Pilot() = default;
  // spec must be resolved (gain set). dt_s: stick period.
  Pilot(const PilotSpec& spec, double dt_s);
  void reset();
  // One stick sample from the error seen now.
  double step(double error_rad);
  // Linear face: Y_p with its delay.
  const lti::StateSpace& linear() const { return linear_; }
  bool saturated() const { return saturated_; }

 private:
  PilotSpec spec_;
  lti::StateSpace linear_;
  MatX Ad_;
  VecX Bd_, Cd_, x_, tmp_;
  double Dd_ = 0, dt_ = 0;
  long long k_ = 0;
  int n_ = 0;
  DelayLine delay_;
  bool saturated_ = false;
};

}  // namespace reckon::sim
