#pragma once
// Inputs for identification flights (thesis Appendix G.1: programmed pitch
// doublets; Morelli & Klein ch. 9): square pulses of +/- amplitude, each a
// whole number of pulse widths long, starting at start_s, zero elsewhere.
//   doublet  +1 -1           (1, 1 pulse widths)
//   3-2-1-1  +1 -1 +1 -1     (3, 2, 1, 1 pulse widths: a wider band of
//                              frequencies for the same peak amplitude)
#include <string>

namespace reckon::identify {

enum class InputShape { doublet, three_two_one_one };

// "doublet" | "3211" | "3-2-1-1"; InputError naming `field` otherwise.
InputShape parse_input_shape(const std::string& text, const std::string& field = "input");
std::string to_string(InputShape s);

struct InputDesign {
  InputShape shape = InputShape::doublet;
  double amplitude = 1.0;     // in the unit of whatever it drives (rad, stick)
  double pulse_width_s = 0.5;
  double start_s = 1.0;
  void validate() const;      // InputError naming "input_design.*"
  double value(double t_s) const;
  double duration_s() const;  // of the pulses, from start_s
};

}  // namespace reckon::identify
