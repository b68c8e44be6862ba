#include "station/fallback_stick.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::station {

KeyboardStick::KeyboardStick(double slew_per_s) : slew_per_s_(slew_per_s) {
  if (!std::isfinite(slew_per_s) || !(slew_per_s > 0.0))
    throw InputError("keyboard_slew_per_s", format_number(slew_per_s), "must be positive and finite");
}

double KeyboardStick::step(bool aft_held, bool forward_held, double now_s) {
  const double dt = started_ ? std::max(0.0, now_s - last_s_) : 0.0;
  started_ = true;
  last_s_ = now_s;
  // Both keys together cancel: the stick springs back to centre.
  const double target = aft_held == forward_held ? 0.0 : (aft_held ? 1.0 : -1.0);
  const double move = slew_per_s_ * dt;
  value_ = value_ < target ? std::min(target, value_ + move) : std::max(target, value_ - move);
  return value_;
}

double mouse_stick(double y_px, double height_px, double full_travel_fraction) {
  if (!(height_px > 0.0)) throw InputError("window height", format_number(height_px), "must be positive");
  if (!(full_travel_fraction > 0.0 && full_travel_fraction <= 1.0))
    throw InputError("mouse_full_travel_fraction", format_number(full_travel_fraction), "must be in (0, 1]");
  const double half = 0.5 * height_px;
  return std::clamp((y_px - half) / (full_travel_fraction * half), -1.0, 1.0);
}

}  // namespace reckon::station
