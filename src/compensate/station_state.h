#pragma once
// The aircraft states the ground station receives by telemetry (thesis
// Section 4.2, 5.5): alpha, q and theta, the fields of StationFrame. The
// measured-state sets of the observer and Kalman predictors are lists of
// these; they are also the model state names the predictors look up.
#include <string>
#include <vector>

#include "compensate/compensator.h"

namespace reckon::compensate {

enum class StationState { alpha, q, theta };

// A measured-state set in telemetry order (the order of the observer's y).
using MeasuredStates = std::vector<StationState>;

// "alpha", "q", "theta": the model state names.
std::string to_string(StationState s);
// InputError naming `field` for anything else.
StationState parse_station_state(const std::string& field, const std::string& text);
// "alpha/q/theta" for a set.
std::string to_string(const MeasuredStates& states, char separator = '/');

// The StationFrame member holding a state, for a pointer resolved once at
// construction (comparing names every frame was about 15 % of the observer
// stage's instructions).
using FrameField = double StationFrame::*;
FrameField frame_field(StationState s);

}  // namespace reckon::compensate
