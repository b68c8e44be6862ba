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
//  - OCM pilot with remnant (thesis 2.4.3): ocm_pilot.h. Its matrices come
//    from hq through the application (sim does not include hq); it has no
//    rational linear face (its predictor is a distributed delay), so
//    linear() is empty and its margins are reported from hq's analysis.
//
// A pilot resolved by an analysis (the Neal-Smith pilot hq finds, the OCM)
// carries `source` and `report` (margins and the analysis' numbers) for the
// outputs.
//
// The delay is a DelayLine on the error (linear interpolation between stick
// samples); the rational part is discretised by zero-order hold at the stick
// period. The stick is limited to +/- stick_limit (its travel).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lti/state_space.h"
#include "lti/transfer_function.h"
#include "sim/delay_line.h"
#include "sim/ocm_pilot.h"
#include "sim/types.h"

namespace reckon::sim {

enum class PilotKind { neal_smith, crossover, ocm };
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
  // OCM: the converged solution (delay_s is its tau), the command RMS that
  // scales its remnant, the window of the perceived rate, remnant on/off.
  std::shared_ptr<const lti::KalmanPredictorRegulator> ocm;
  double command_rms_rad = 0.0;
  double rate_window_s = 0.0;
  bool remnant = true;
  // Filled by an analysis that chose this pilot (outputs only).
  std::string source;
  std::vector<std::pair<std::string, double>> report;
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
  void reset(std::uint64_t remnant_seed = 0);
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
  OcmPilotDynamics ocm_;
  bool saturated_ = false;
};

}  // namespace reckon::sim
