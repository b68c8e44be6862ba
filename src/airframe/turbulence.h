#pragma once
// Turbulence forming filters (thesis eq. 5.1; criteria.md 4; MIL-F-8785C,
// MIL-HDBK-1797): SISO filters H(s) from white noise to the vertical gust
// w_g (m/s). The one implementation the Kalman predictor's design
// (compensate) and the simulation's turbulence (sim) use.
//
// Normalisation (criteria.md 4, MIL-F-8785C): the filters are written so that
// sigma^2 = integral_0^inf |H(jw)|^2 dw, i.e. they are driven by white noise of
// two-sided intensity W = pi (E[n(t) n(t+tau)] = pi delta(tau)).
//
//  - von_karman_5_1: thesis eq. 5.1 in the unfactored MIL-HDBK-1797 form of
//    the rational von Karman approximation, T = L/V:
//      H = sigma sqrt(L/(pi V)) (1 + 2.7478 T s + 0.3398 T^2 s^2)
//                               / (1 + 2.9958 T s + 1.9754 T^2 s^2 + 0.1539 T^3 s^3)
//  - von_karman_5_1_factored: eq. 5.1 as the thesis prints it, factored,
//    a = V/L, with the gain of the unfactored form (0.3398/0.1539 = 2.2079):
//      H = k (s + .38 a)(s + 7.7 a)/((s + .48 a)(s + 1.22 a)(s + 11.1 a)),
//      k = 2.2079 a sigma sqrt(L/(pi V))
//    (the Section 5.5 Kalman predictor's turbulence states, eq. 5.3-5.4).
//  - dryden: H = sigma sqrt(L/(pi V)) (1 + sqrt(3) T s)/(1 + T s)^2.
//  - thesis_monic_5_1: the factored eq. 5.1 with k = 1 (monic, no sigma),
//    driven by white noise of intensity `intensity` (the Kalman design's
//    Q = 0.01, eq. 5.10, read as the simulation's noise intensity).
// L = 500 ft and V = 69.7 ft/s in the thesis; sigma is not stated.
#include <string>

#include "lti/state_space.h"

namespace reckon::airframe {

enum class TurbulenceKind { none, von_karman_5_1, von_karman_5_1_factored, dryden, thesis_monic_5_1 };
std::string to_string(TurbulenceKind k);
// The text of an experiment file: none, von_karman_5_1, dryden,
// thesis_monic_5_1 (InputError naming `field` otherwise).
TurbulenceKind turbulence_kind_from_string(const std::string& field, const std::string& s);

struct TurbulenceSpec {
  TurbulenceKind kind = TurbulenceKind::none;
  double sigma_w_m_s = 0.0;       // all but thesis_monic_5_1
  double scale_length_m = 152.4;  // L (500 ft)
  double intensity = 0.01;        // thesis_monic_5_1: the white noise's intensity
  void validate() const;          // InputError naming "turbulence.*"
};

// The forming filter, input "w" (white noise of intensity noise_intensity()),
// output "w_g" (m/s), states z1.. (InputError for kind none, V <= 0).
lti::StateSpace turbulence_filter(const TurbulenceSpec& spec, double airspeed_m_s);
// Two-sided intensity of the white noise that drives turbulence_filter().
double noise_intensity(const TurbulenceSpec& spec);
// Stationary variance of w_g: C P C' with A P + P A' + W B B' = 0.
double turbulence_variance(const TurbulenceSpec& spec, double airspeed_m_s);

}  // namespace reckon::airframe
