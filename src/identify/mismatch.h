#pragma once
// The MIL-STD-1797A mismatch cost between a higher-order system (HOS) and a
// lower-order equivalent system (LOES), after Hodgkinson:
//   M = (20/n) sum_i [ (G_HOS - G_LOES)^2 + 0.01745 (phi_HOS - phi_LOES)^2 ]
// with gain G in dB and phase phi in degrees at n frequencies log-spaced
// over 0.1-10 rad/s (the 0.01745 weight makes 1 dB count like 7.57 deg).
// The limits usually applied: M <= 10 is an unnoticeable mismatch; above
// 100 the LOES does not describe the aircraft (docs/identify.md).
#include <vector>

namespace reckon::identify {

struct FrequencyPoint {
  double w_rad_s = 0.0;
  double gain_db = 0.0;
  double phase_deg = 0.0;
};

inline constexpr double kMismatchPhaseWeight = 0.01745;  // per deg^2, MIL-STD-1797A
inline constexpr double kMismatchLimit = 10.0;           // "unnoticeable" (Hodgkinson)

// Both responses on the same grid; RECKON_DEMAND on differing sizes.
double mismatch_cost(const std::vector<FrequencyPoint>& higher, const std::vector<FrequencyPoint>& lower);

// n log-spaced frequencies from w_min to w_max inclusive; InputError (loes.*) for
// w_min <= 0, w_max <= w_min or n < 2.
std::vector<double> log_spaced(double w_min_rad_s, double w_max_rad_s, int n);

}  // namespace reckon::identify
