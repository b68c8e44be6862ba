#include "compensate/station_state.h"

#include "common/error.h"

namespace reckon::compensate {

std::string to_string(StationState s) {
  switch (s) {
    case StationState::alpha: return "alpha";
    case StationState::q: return "q";
    case StationState::theta: return "theta";
  }
  RECKON_DEMAND(false, "unknown StationState");
  return {};
}

StationState parse_station_state(const std::string& field, const std::string& text) {
  if (text == "alpha") return StationState::alpha;
  if (text == "q") return StationState::q;
  if (text == "theta") return StationState::theta;
  throw InputError(field, text, "the station receives only alpha, q and theta");
}

std::string to_string(const MeasuredStates& states, char separator) {
  std::string out;
  for (StationState s : states) out += (out.empty() ? "" : std::string(1, separator)) + to_string(s);
  return out;
}

FrameField frame_field(StationState s) {
  switch (s) {
    case StationState::alpha: return &StationFrame::alpha_delayed_rad;
    case StationState::q: return &StationFrame::q_delayed_rad_s;
    case StationState::theta: return &StationFrame::theta_delayed_rad;
  }
  RECKON_DEMAND(false, "unknown StationState");
  return nullptr;
}

}  // namespace reckon::compensate
