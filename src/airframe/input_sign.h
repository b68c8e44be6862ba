#pragma once
// The sign convention of a model's control input. Every criterion, the
// compensator design and the study read theta per AFT stick with a positive
// low-frequency gain (the pilot's sign, aircraft.h); most models brought from
// outside are in body axes (positive elevator trailing edge down, negative
// theta/delta_e). A file may state its convention ("sign": "pilot" | "body");
// when it does not, the sign is read from the low-frequency asymptote of the
// attitude response, and refused when that asymptote does not decide it.
#include <string>

#include "lti/state_space.h"

namespace reckon::airframe {

enum class SignConvention { pilot, body };

// "pilot" or "body"; InputError naming `field` for anything else.
SignConvention parse_sign_convention(const std::string& text, const std::string& field = "sign");
std::string to_string(SignConvention c);

// What the reader did with the file's input.
struct InputSign {
  // +1: the file was read as its format defines it; -1: its control input
  // was negated (the B and D column of a state-space JSON; the elevator
  // derivatives or K_theta of an aircraft TOML) to reach the pilot's sign.
  int factor = 1;
  SignConvention convention = SignConvention::pilot;  // the file's own convention
  bool stated = false;  // true: the file said so; false: detected
};

// Below this frequency the attitude response must keep one sign for it to be
// decided: the pilot's band, which holds every Level 1 bandwidth of the
// Bandwidth chart (6.5-8.8 rad/s, criteria.md 1.3).
inline constexpr double kSignBandRadS = 10.0;

// Sign (+1 or -1) of the low-frequency asymptote c of channel (0, 0),
// G(s) -> c s^-k as s -> 0 (k free integrators net of zeros at the origin),
// read from (jw)^k G(jw) three decades below the lowest non-zero pole or zero.
// InputError naming `field` when it cannot be decided: a response that is
// identically zero, or an odd number of real right-half-plane zeros and poles
// below `band_rad_s`, each of which reverses the sign between low frequency
// and the band where the pilot closes the loop.
int low_frequency_sign(const lti::StateSpace& sys, const std::string& field = "sign",
                       double band_rad_s = kSignBandRadS);

}  // namespace reckon::airframe
