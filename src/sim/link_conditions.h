#pragma once
// A time-varying link for a run (issue 7 items 7-8): the downlink's added
// delay (a link::DelayProfile, the type the relay uses too), telemetry
// dropouts, and how the predictor's horizon is set (link::HorizonPolicy).
//
// What the engine does with it (engine.h): each telemetry sample taken at
// s arrives at s + downlink_s + d(s), d from the profile evaluated at the
// telemetry rate; samples arriving inside a dropout are lost. Each display
// frame shows the newest sample that has arrived (link::TelemetryReceiver:
// time stamps decide, a late, overtaken sample is discarded, as a ground
// station does), so the data shown is t - s old. A frame with no newer
// sample is stale: the predictor holds its last good state
// (compensate::StationFrame::fresh). After link_timeout_s of silence the
// link is lost (link::LinkMonitor): the display freezes on the last shown
// pitch and the run records "link lost" until a sample arrives. The
// horizon comes from link::HorizonTracker.
#include <cmath>
#include <optional>
#include <vector>

#include "link/delay_profile.h"
#include "link/horizon_tracker.h"

namespace reckon::sim {

using link::HorizonPolicy;

struct Interval {
  double start_s = 0, end_s = 0;  // [start, end)
};

struct LinkConditions {
  // The downlink's added delay against run time; none: delays.additional_s, constant.
  std::optional<link::DelayProfile> added_delay;
  std::vector<Interval> dropouts;  // arrival-time intervals in which every telemetry sample is lost
  // Silence before "link lost": link::kDefaultLinkTimeout_s (0.3 s), the
  // same as the station's LinkMonitor.
  double link_timeout_s = 0.3;
  HorizonPolicy horizon = HorizonPolicy::fixed;
  double fixed_horizon_s = NAN;    // fixed: the horizon; NaN: mean of the added delay over the run
  // Added to every policy's horizon (fixed, tracking, oracle): e.g. 0.183
  // to predict over the baseline as well (reproduce sim's horizon row).
  double horizon_offset_s = 0.0;
  // Tracking: EWMA gain per fresh frame (1/16, RFC 3550's, as
  // link::LatencyEstimator), measurement noise (std) on each latency
  // sample, and the time stamp resolution (MAVLink time_boot_ms: 1 ms).
  double tracking_gain = 1.0 / 16.0;
  double latency_noise_s = 0.002;
  double stamp_resolution_s = 0.001;
  double max_horizon_s = 2.0;      // horizons the predictor is prepared for

  bool active() const { return added_delay.has_value() || !dropouts.empty(); }
  void validate() const;
};

}  // namespace reckon::sim
