#pragma once
// Inputs for identification flights (issue 18 item 2; thesis Appendix G.1:
// programmed pitch doublets; Morelli & Klein ch. 9): square pulses of
// +/- amplitude, each a whole number of pulse widths long, starting at
// start_s, zero elsewhere.
//   doublet  +1 -1           (1, 1 pulse widths)
//   3-2-1-1  +1 -1 +1 -1     (3, 2, 1, 1 pulse widths: a wider band of
//                              frequencies for the same peak amplitude)
// A flight-test engineer flies one open loop, the pilot out of the loop:
// sim experiments ([input]), reckon-uav (--input) and the station's
// identification points all fly it as the stick that commands this
// elevator (input_stick), in place of the pilot's.
#include <string>

namespace reckon::sim {

enum class InputShape { doublet, three_two_one_one };

// "doublet" | "3211" | "3-2-1-1"; InputError naming `field` otherwise.
InputShape parse_input_shape(const std::string& text, const std::string& field = "input");
std::string to_string(InputShape s);

struct InputDesign {
  InputShape shape = InputShape::doublet;
  double amplitude = 1.0;     // in the unit of whatever it drives (rad of elevator here)
  double pulse_width_s = 0.5;
  double start_s = 1.0;
  void validate() const;      // InputError naming "input_design.*"
  double value(double t_s) const;
  double duration_s() const;  // of the pulses, from start_s
};

// The input in the units a flight-test card gives it, checked against the
// documented ranges (common/limits.h): amplitude in deg of elevator (body
// axes, trailing edge down positive, either sign, not 0), pulse width and
// start in s. InputError naming prefix + "amplitude_deg" | "pulse_s" |
// "start_s" | "kind" and the value. The design's amplitude is in rad.
InputDesign identification_input(const std::string& kind, double amplitude_deg, double pulse_s, double start_s,
                                 const std::string& prefix);

// "doublet:amplitude_deg=2,pulse_s=0.5,start_s=1" (the keys of an
// experiment's [input], any order; start_s defaults to 1, pulse_s to 0.5,
// amplitude_deg is required). InputError naming `field` and the key.
InputDesign parse_identification_input(const std::string& text, const std::string& field);

// The stick (sim's units, aft positive) that commands the input's elevator
// at t_s: delta_e = -K_G x_s (sim/engine.h), so x_s = -delta_e / K_G.
double input_stick(const InputDesign& d, double stick_gain, double t_s);

// The design as parse_identification_input reads it back (17 digits).
std::string input_spec(const InputDesign& d);

// The [input] table's text for the design (a station point writes it into
// its experiment; parse it back with the experiment parser).
std::string input_toml(const InputDesign& d);

}  // namespace reckon::sim
