#pragma once
// `reckon reproduce link` (issue 7 item 8): RMSTE under a time-varying
// link delay for a predictor whose horizon is
//   none      no compensator (the display shows the delayed pitch);
//   fixed     a fixed horizon: the delay profile's time average over the run;
//   tracking  the latency the station measures (display time - sample time
//             stamp, 1 ms stamps, 2 ms measurement noise), smoothed by an
//             EWMA (gain 1/16 per frame), minus the known 33 ms downlink;
//   oracle    the true age of the shown sample (a bound no station reaches);
// on the Section 5.5 loop (utility-uav, crossover pilot, eq. 5.1
// turbulence plus the 4 ft/s gust, eq. 5.11 sensor noise). Profiles may
// carry dropouts, which exercise the hold and "link lost".
#include <cstdint>
#include <string>
#include <vector>

#include "sim/monte_carlo.h"

namespace reckon::sim {

struct LinkProfileCase {
  std::string name;         // e.g. "ramp:0.1:0.4:45" (link::DelayProfile text)
  std::string description;  // for the table
  link::DelayProfile added_delay;
  std::vector<Interval> dropouts;
};

struct LinkStudyOptions {
  int runs = 20;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string compensator = "kalman:measure=alpha-q-theta-kalman,deadband=on";
  std::string task = "mil1797a-1a";
  double pilot_omega_c_rad_s = 1.5;  // as reproduce sim
  double pilot_delay_s = 0.25;
  double turbulence_sigma_ft_s = 1.0;
  double link_timeout_s = 0.3;       // link::kDefaultLinkTimeout_s
  double latency_noise_s = 0.002;
  double tracking_gain = 1.0 / 16.0;
  double horizon_offset_s = 0.0;  // added to the fixed, tracking and oracle horizons
};

struct LinkPolicyResult {
  std::string policy;  // none, fixed, tracking, oracle
  PointSummary summary;
  double fixed_horizon_s = 0;  // fixed: the horizon used
  Summary horizon_mean_ms, horizon_rms_error_ms, lost_s, stale_frames, losses;
  Summary baseline_error_deg;  // LinkRunStats::rms_baseline_error_rad, deg
};

struct LinkStudyRow {
  LinkProfileCase profile;
  double mean_delay_s = 0, max_delay_s = 0;
  std::vector<LinkPolicyResult> policies;
};

struct LinkStudy {
  std::vector<LinkStudyRow> rows;
  std::string aircraft, compensator, task_label;
  bool task_synthetic = false;
  PilotSpec pilot;
  double uplink_s = 0, downlink_s = 0;
  int runs = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> assumptions;
};

// The policies every row is flown with.
const std::vector<std::string>& link_study_policies();

// InputError for runs < 2 or a profile the loop cannot carry.
LinkStudy run_link_study(const LinkStudyOptions& o, const std::vector<LinkProfileCase>& profiles);

}  // namespace reckon::sim
