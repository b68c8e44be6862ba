#pragma once
// A delay-free linear block G_b in series with the plant: the `tf:` and `ss:`
// compensator forms (a designer's own compensator given as a transfer
// function or a state-space JSON).
//
//   Linear face: the pilot sees plant(s) e^{-s d} G_b(s), G_b on the pilot's
//   output in front of the plant (lti::DelayedSystem::after), as the lead/lag's
//   G_c is (lead_lag.h).
//   Discrete face: G_b discretised by zero-order hold at the frame, stepping on
//   the displayed pitch, as the lead/lag stage does. For a linear SISO G_b the
//   transfer from the pilot's output to the display is the same either way.
#include <string>

#include "lti/delayed_system.h"
#include "lti/state_space.h"

namespace reckon::compensate {

class SeriesBlock {
 public:
  // InputError naming `field`: not single-input single-output, a delay of
  // its own, or non-finite matrices.
  SeriesBlock(const lti::StateSpace& block, const std::string& field);
  const lti::StateSpace& state_space() const { return block_; }
  lti::DelayedSystem pilot_view(const lti::StateSpace& plant, double additional_delay_s) const;

 private:
  lti::StateSpace block_;
};

// x[k+1] = Ad x[k] + Bd u[k], y[k] = Cd x[k] + Dd u[k]; preallocated, no
// allocation per step.
class DiscreteSeriesBlock {
 public:
  DiscreteSeriesBlock(const SeriesBlock& block, double dt_s);
  double step(double input);
  // Steady state for a constant input, x = (I - Ad)^{-1} Bd u; a block with a
  // pole at z = 1 (an integrator) has none and starts at x = 0.
  void reset(double input = 0.0);
  int n_states() const { return static_cast<int>(x_.size()); }

 private:
  lti::Matrix Ad_, Bd_, Cd_;
  double Dd_ = 0.0;
  lti::Vector x_, next_, rest_;  // rest_: the steady state per unit input (empty when there is none)
};

}  // namespace reckon::compensate
