#pragma once
// The vertical gust: how it enters the aircraft (thesis eq. 5.2) and the
// 1 - cos discrete gust (MIL-F-8785C 3.7.3; thesis 3.2.2 and 5.5.2). The
// one implementation compensate's Kalman design and sim's plant use.
//
// A vertical gust w_g changes the aerodynamic angle of attack by
// alpha_g = w_g / u0 and acts through the bare airframe's alpha derivatives:
//   B_g = [Z_alpha/u0; M_alpha + M_alpha_dot Z_alpha/u0] per rad of alpha_g
// on the states alpha and q, zero on every other state (eq. 5.2; the alpha
// column of the short-period A, eq. 4.6).
//
// Discrete gust: w = (peak/2)(1 - cos(omega (t - start))) for
// start <= t <= start + T, T = pi/omega for the ramp (then held at the peak)
// and 2 pi/omega for the bump (back to zero).
#include <string>

#include "airframe/aircraft.h"
#include "lti/state_space.h"

namespace reckon::airframe {

// B_g per rad of gust angle of attack, one row per state of `model`, which
// must have states named alpha and q (InputError naming `field` otherwise).
lti::Matrix gust_alpha_input(const Aircraft& ac, const lti::StateSpace& model, const std::string& field);
// The same per m/s of vertical gust (B_g / u0); InputError for u0 <= 0.
lti::Matrix gust_input(const Aircraft& ac, const lti::StateSpace& model, const std::string& field);

enum class GustShape { bump, ramp };
std::string to_string(GustShape s);
// "bump" | "ramp"; InputError naming `field` otherwise.
GustShape gust_shape_from_string(const std::string& field, const std::string& s);

struct GustSpec {
  double peak_m_s = 0.0;  // 0: none
  double start_s = 0.0;
  double omega_rad_s = 3.5;
  GustShape shape = GustShape::bump;
  void validate() const;  // InputError naming "gust.*"
  double value(double t_s) const;
};

}  // namespace reckon::airframe
