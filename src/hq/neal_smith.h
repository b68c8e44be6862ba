#pragma once
// Neal-Smith criterion (thesis 2.4.2, eq. 2.17; criteria.md 2.1-2.4): the
// pilot Y_p = K_p e^{-tau s} (tau_p1 s + 1)/(tau_p2 s + 1) closes the pitch
// loop, choosing gain and lead/lag to reach the bandwidth (closed-loop phase
// -90 deg at omega_BW) with a droop no worse than -3 dB below it; graded by
// pilot compensation at omega_BW against closed-loop resonance.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hq/category.h"
#include "lti/delayed_system.h"

namespace reckon::hq {

// original (Neal & Smith 1970: pilot delay 0.3 s) or milstd (MIL-STD-1797A:
// 0.25 s, and (5s+1)/s when the plant has no free s); airframe's enum.
using airframe::NealSmithVariant;
// "original", "milstd" (or "mil-std", "1797a"); InputError naming `field`.
NealSmithVariant parse_neal_smith_variant(const std::string& text, const std::string& field = "--variant");

// Table 2.1 (criteria.md 2.2): A 3.5, B 1.5, C (landing) 2.5 rad/s.
double neal_smith_bandwidth_rad_s(Category c);

struct NealSmithOptions {
  NealSmithVariant variant = NealSmithVariant::original;
  std::optional<double> bandwidth_rad_s;  // overrides the category's Table 2.1 value
  Category category = Category::A;
  double droop_db = -3.0;
  // Closed-loop stability, which the criterion presumes but does not define,
  // is checked with the pilot rolled off by p/(s + p): the fast pole at
  // s = -20 the thesis gave its Neal-Smith pilot (Section 3.2.2), "far enough
  // above the pilot's" bandwidth not to matter there. Without it a pure-lead
  // pilot has unbounded gain, and against a loop with direct feedthrough (the
  // state predictor's D = C Phi B of eq. 3.9) every pilot would be unstable.
  // Resonance, droop and compensation are those of the eq. 2.17 pilot; the
  // resonance is searched below p, where that pilot is meaningful.
  // 0 checks the pure lead/lag pilot and searches up to 30 omega_BW.
  double stability_pole_rad_s = 20.0;
  // The 2 dB relaxation (criteria.md 2.3; docs/hq.md): when the pilot that
  // meets the droop rule leaves a resonance below `relaxed_resonance_db`,
  // he is taken to reduce his droop further, trading it for resonance up to
  // that value: among the stable pilots on the -90 deg contour with a droop
  // no worse than droop_db, the one whose resonance equals 2 dB and whose
  // droop is least. Off by default (the thesis's Neal-Smith has no such rule).
  bool relax_2db = false;
  double relaxed_resonance_db = 2.0;
};

struct NealSmithResult {
  NealSmithVariant variant = NealSmithVariant::original;
  double bandwidth_rad_s = 0.0;
  double pilot_delay_s = 0.0;
  bool integrator_added = false;      // the MIL-STD-1797A (5s+1)/s term
  double stability_pole_rad_s = 0.0;  // roll-off used in the stability check (0: none)
  std::optional<double> pilot_gain;   // K_p
  std::optional<double> lead_s;       // tau_p1
  std::optional<double> lag_s;        // tau_p2 (0 for pure lead)
  std::optional<double> compensation_deg;  // angle of the lead/lag at omega_BW
  std::optional<double> resonance_db;      // max |theta/theta_c| above the droop frequency
  std::optional<double> resonance_rad_s;   // where it occurs
  std::optional<double> droop_db;          // min |theta/theta_c| for w <= omega_BW
  std::optional<double> phase_margin_deg;  // at the lowest gain crossover of the pilot-vehicle loop
  std::optional<double> closed_loop_damping;  // of the closed-loop pole nearest the resonance (Pade)
  std::optional<int> level;
  // True when the 2 dB relaxation moved the pilot off the droop rule's one.
  bool relaxed_2db = false;
  std::vector<std::pair<std::string, std::string>> reasons;
};

// Throws InputError for an unstable plant, a bandwidth <= 0, a droop >= 0.
// Returns empty fields with a reason when no stable pilot meets the rules.
NealSmithResult neal_smith(const lti::DelayedSystem& sys, const NealSmithOptions& opts = {});

// The pilot's lead/lag for compensation angle phi at omega_BW (criteria.md 2.3):
// phi >= 0 pure lead tau_p2 = 0, tau_p1 = tan(phi)/omega_BW; phi < 0 the
// lead/lag with its phase extremum at omega_BW, tau_p1 tau_p2 omega_BW^2 = 1.
std::pair<double, double> neal_smith_lead_lag(double phi_deg, double omega_bw_rad_s);

}  // namespace reckon::hq
