#include "compensate/input_model.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::compensate {

void InputModel::validate() const {
  if (!(deadband >= 0) || !std::isfinite(deadband)) throw InputError("deadband", format_number(deadband), "must be finite and >= 0");
  if (!(limit > 0)) throw InputError("limit", format_number(limit), "must be > 0");
}

double InputModel::apply(double u) const {
  const double c = std::clamp(u, -limit, limit);
  if (c > deadband) return c - deadband;
  if (c < -deadband) return c + deadband;
  return 0.0;
}

InputModel input_model_from_aircraft(const airframe::Aircraft& ac, bool with_deadband, bool with_limits) {
  InputModel m;
  if (!(ac.stick_gain > 0)) throw InputError("stick_gain", format_number(ac.stick_gain), "must be > 0");
  if (with_deadband) m.deadband = ac.elevator_deadband_rad / ac.stick_gain;
  if (with_limits && ac.elevator_limit_rad > 0) m.limit = ac.elevator_limit_rad / ac.stick_gain;
  m.validate();
  return m;
}

}  // namespace reckon::compensate
