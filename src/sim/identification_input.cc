#include "sim/identification_input.h"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <span>
#include <sstream>
#include <string>

#include "common/error.h"
#include "common/limits.h"
#include "common/number.h"

namespace reckon::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::array<int, 2> kDoublet{1, 1};
constexpr std::array<int, 4> k3211{3, 2, 1, 1};

// The shortest text that reads back as the same double.
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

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

InputDesign identification_input(const std::string& kind, double amplitude_deg, double pulse_s, double start_s,
                                 const std::string& prefix) {
  InputDesign d;
  d.shape = parse_input_shape(kind, prefix + "kind");
  check_range(prefix + "amplitude_deg", amplitude_deg, limits::input_amplitude_deg);
  if (amplitude_deg == 0.0) throw InputError(prefix + "amplitude_deg", "0", "must be non-zero (either sign)");
  d.amplitude = amplitude_deg * kDeg;
  d.pulse_width_s = check_range(prefix + "pulse_s", pulse_s, limits::input_pulse_s);
  d.start_s = check_range(prefix + "start_s", start_s, limits::input_start_s);
  d.validate();
  return d;
}

InputDesign parse_identification_input(const std::string& text, const std::string& field) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  double amplitude_deg = NAN, pulse_s = 0.5, start_s = 1.0;
  bool have_amplitude = false;
  std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  std::istringstream items(rest);
  for (std::string item; std::getline(items, item, ',');) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if (eq == std::string::npos) throw InputError(field + " " + key, "'" + item + "'", "must be KEY=VALUE");
    const std::string value = item.substr(eq + 1);
    const auto v = to_finite_number(value);
    if (!v) throw InputError(field + " " + key, "'" + value + "'", "not a finite number");
    if (key == "amplitude_deg") amplitude_deg = *v, have_amplitude = true;
    else if (key == "pulse_s") pulse_s = *v;
    else if (key == "start_s") start_s = *v;
    else throw InputError(field, "'" + key + "'", "unknown key: amplitude_deg, pulse_s, start_s");
  }
  if (!have_amplitude) throw InputError(field + " amplitude_deg", "(missing)", "give KIND:amplitude_deg=A[,pulse_s=W][,start_s=S]");
  return identification_input(kind, amplitude_deg, pulse_s, start_s, field + " ");
}

double input_stick(const InputDesign& d, double stick_gain, double t_s) { return -d.value(t_s) / stick_gain; }

std::string input_spec(const InputDesign& d) {
  return to_string(d.shape) + ":amplitude_deg=" + shortest(d.amplitude / kDeg) + ",pulse_s=" + shortest(d.pulse_width_s) +
         ",start_s=" + shortest(d.start_s);
}

std::string input_toml(const InputDesign& d) {
  std::string amplitude = shortest(d.amplitude / kDeg), pulse = shortest(d.pulse_width_s), start = shortest(d.start_s);
  // TomlTable::number reads "2" (a TOML integer) as well as "0.3" or "1e-05".
  return "[input]\nkind = \"" + to_string(d.shape) + "\"\namplitude_deg = " + amplitude + "\npulse_s = " + pulse +
         "\nstart_s = " + start + "\n";
}

}  // namespace reckon::sim
