#include "identify/input_design.h"

#include <array>
#include <cmath>
#include <span>

#include "common/error.h"

namespace reckon::identify {

namespace {

constexpr std::array<int, 2> kDoublet{1, 1};
constexpr std::array<int, 4> k3211{3, 2, 1, 1};

std::span<const int> widths(InputShape s) {
  if (s == InputShape::doublet) return kDoublet;
  return k3211;
}

}  // namespace

InputShape parse_input_shape(const std::string& text, const std::string& field) {
  if (text == "doublet") return InputShape::doublet;
  if (text == "3211" || text == "3-2-1-1") return InputShape::three_two_one_one;
  throw InputError(field, text, "must be doublet or 3211");
}

std::string to_string(InputShape s) { return s == InputShape::doublet ? "doublet" : "3211"; }

void InputDesign::validate() const {
  if (!std::isfinite(amplitude) || amplitude == 0.0)
    throw InputError("input_design.amplitude", format_number(amplitude), "must be finite and non-zero");
  if (!std::isfinite(pulse_width_s) || pulse_width_s <= 0.0)
    throw InputError("input_design.pulse_width_s", format_number(pulse_width_s), "must be positive and finite");
  if (!std::isfinite(start_s) || start_s < 0.0)
    throw InputError("input_design.start_s", format_number(start_s), "must be finite and >= 0");
}

double InputDesign::duration_s() const {
  int n = 0;
  for (int w : widths(shape)) n += w;
  return n * pulse_width_s;
}

double InputDesign::value(double t_s) const {
  double edge = start_s, sign = 1.0;
  if (t_s < edge) return 0.0;
  for (int w : widths(shape)) {
    edge += w * pulse_width_s;
    if (t_s < edge) return sign * amplitude;
    sign = -sign;
  }
  return 0.0;
}

}  // namespace reckon::identify
