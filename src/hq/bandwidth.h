#pragma once
// MIL-STD-1797A pitch-attitude Bandwidth criterion (thesis 2.4.1, eq. 2.14;
// criteria.md section 1): omega_180, omega_BW_phase, omega_BW_gain, omega_BW,
// the phase delay tau_p, the Level and the CHR regressions eq. 2.15/2.16.
// Input is theta per pilot input with every delay in it (DelayedSystem).
#include <optional>
#include <string>

#include "hq/category.h"
#include "hq/factored_response.h"
#include "hq/response_walk.h"
#include "lti/delayed_system.h"

namespace reckon::hq {

struct BandwidthOptions {
  Category category = Category::A;
  double w_min_rad_s = 1e-3;  // analysis range; the walk starts here
  double w_max_rad_s = 1e3;   // no crossing above this is looked for
};

enum class BandwidthLimit { gain, phase };

struct BandwidthResult {
  // Lowest frequency where the unwrapped phase reaches -180 deg.
  std::optional<double> omega_180_rad_s;
  // Highest frequency (below omega_180 when it exists) up to which the phase
  // stays at or above -135 deg: the last downward crossing of -135 deg.
  std::optional<double> omega_bw_phase_rad_s;
  // Highest frequency below omega_180 where the gain is 6 dB above the gain
  // at omega_180 (6 dB gain margin), not an absolute -6 dB point.
  std::optional<double> omega_bw_gain_rad_s;
  std::optional<double> omega_bw_rad_s;  // the lesser of the two
  std::optional<BandwidthLimit> limited_by;
  // Eq. 2.14: tau_p = -(Phi(2 omega_180) + 180) / (57.3 * 2 omega_180), with
  // 57.3 read as 180/pi exactly.
  std::optional<double> tau_p_s;
  std::optional<int> level;               // 1, 2 or 3 for `category`
  // When the phase never reaches -180 deg, tau_p and `level` are undefined;
  // this is the chart's Level at tau_p = 0 for the measured omega_BW, marked
  // as such (docs/hq.md: MIL-STD-1797A states no rule for the case; the
  // required bandwidth only rises with tau_p, and a response that never
  // reaches -180 deg has no phase roll-off beyond it to measure). Empty
  // whenever `level` is set.
  std::optional<int> level_at_zero_tau_p;
  std::optional<double> chr_fixed_base;   // eq. 2.15
  std::optional<double> chr_inflight;     // eq. 2.16
  Category category = Category::A;
  // Why a field is empty, keyed by its JSON name ("tau_p_s", ...).
  std::vector<std::pair<std::string, std::string>> reasons;
};

// Throws InputError for an unstable rational part (poles in the right half
// plane; free integrators are allowed) since the open-loop response then says
// nothing about the steady-state gain and phase the criterion reads, and for
// a response that is identically zero.
BandwidthResult bandwidth(const lti::DelayedSystem& sys, const BandwidthOptions& opts = {});

// The criterion over added delays of one system: sys.with_extra_delay(d) for
// every d, at the cost of one factorisation and one frequency walk. The delay
// every path shares (sys's least path delay plus d) is kept out of the walk:
// the walk samples the rest, G1 = G e^{jw tau_common}, with its 2 deg /
// 0.5 dB guards, and each delay's phase is G1's minus w tau exactly, so a
// crossing is bracketed by a sign change on that grid (the delay's phase is
// monotone, G1's turns by at most 2 deg per step) and refined by Brent's
// method on the exact-delay phase or gain. at(d) equals bandwidth() of the
// delayed system to round-off; bandwidth() is at(0). One sweep must not be
// shared between threads.
class BandwidthSweep {
 public:
  explicit BandwidthSweep(const lti::DelayedSystem& sys, const BandwidthOptions& opts = {});
  BandwidthResult at(double extra_delay_s) const;

 private:
  BandwidthOptions opts_;
  double common_delay_s_ = 0.0;
  FactoredResponse g1_;  // G without the common delay
  // G1 walked from w_min, extended only as far as a delay's crossings need
  // (at most the first sample past w_max, or 2 omega_180): so one point
  // costs no more than a walk of its own. Not thread-safe (at() extends it).
  mutable std::optional<ResponseWalk> walk_;
};

std::string to_string(BandwidthLimit l);

}  // namespace reckon::hq
