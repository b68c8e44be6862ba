#pragma once
// The discrete faces of the spec's compensators as DiscreteCompensator
// stages (compensator.h): each adapts one design's Discrete... class to a
// StationFrame and fills the DisplayOutput. Built by the factory (factory.h).
#include <memory>

#include "compensate/compensator.h"
#include "compensate/lead_lag.h"
#include "compensate/observer_predictor.h"
#include "compensate/series_block.h"
#include "compensate/state_predictor.h"
#include "compensate/velocity_predictor.h"
#include "compensate/washout.h"

namespace reckon::compensate {

// Shows theta_D.
std::unique_ptr<DiscreteCompensator> make_pass_through_stage();
// Filters the displayed pitch (lead_lag.h).
std::unique_ptr<DiscreteCompensator> make_lead_lag_stage(const LeadLag& design, double dt_s);
// Eq. 2.25 on (theta_D, q_D); horizon the design delay.
std::unique_ptr<DiscreteCompensator> make_velocity_stage(const VelocityPredictor& design);
// The full-state predictor on (alpha, q, theta)_D as its model names them;
// a stale frame predicts from the last good state. InputError naming
// `compensator model state` for a model state the station does not receive.
std::unique_ptr<DiscreteCompensator> make_state_stage(const StatePredictor& design, double dt_s);
// The observer (Luenberger or Kalman) on its measured states.
std::unique_ptr<DiscreteCompensator> make_observer_stage(const ObserverPredictor& design, double dt_s);
// The display law (display_law.h, eq. 4.14-4.17) after `inner`: shown =
// theta_D + washout(theta_pred - theta_D). inner null: the washout alone,
// theta_pred = theta_D.
std::unique_ptr<DiscreteCompensator> make_washout_stage(std::unique_ptr<DiscreteCompensator> inner, const Washout& washout, double dt_s);
// A tf:/ss: block filtering the displayed pitch (series_block.h).
std::unique_ptr<DiscreteCompensator> make_series_block_stage(const SeriesBlock& block, double dt_s);

}  // namespace reckon::compensate
