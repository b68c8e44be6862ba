#pragma once
// The predictor's horizon from the measured link (issue 7 item 8, issue 13
// item 1): the delay a predictor must look ahead is the latency of the
// telemetry it is given, less the part it does not compensate, plus the
// delay added after the measurement (the station's buffered video frames):
//
//   horizon = clamp(tau + buffered_delay_s + offset_s, 0, max_horizon_s)
//
// with tau, by policy,
//   fixed     none: the horizon stays fixed_horizon_s;
//   tracking  the smoothed measured latency - known_latency_s (an EWMA, gain
//             1/16 per sample, LatencyEstimator::smoothed_s);
//   oracle    the last measured latency - known_latency_s as it is
//             (LatencyEstimator::last_s; fed the true age in simulation, a
//             bound no station reaches).
// Every policy starts a run at fixed_horizon_s (the design horizon), until
// the first measurement. The tracker is fed one latency per telemetry sample
// (on_latency): a real-time driver at each arrival (arrival time - the
// sample's time stamp), the batch simulation at the frame that shows the
// sample (display time - time stamp). No allocation.
#include <string>

#include "link/latency.h"

namespace reckon::link {

enum class HorizonPolicy { fixed, tracking, oracle };
std::string to_string(HorizonPolicy p);
// InputError naming `field` unless text is fixed, tracking or oracle.
HorizonPolicy horizon_policy_from_string(const std::string& field, const std::string& text);

struct HorizonOptions {
  HorizonPolicy policy = HorizonPolicy::fixed;
  double fixed_horizon_s = 0.0;   // the design horizon (offset already in it)
  double offset_s = 0.0;          // added to the tracking and oracle horizons
  double known_latency_s = 0.0;   // taken off each measurement (sim: the fixed 33 ms downlink)
  double buffered_delay_s = 0.0;  // added after the measurement (station: N x 33.3 ms frames)
  double gain = 1.0 / 16.0;       // tracking: EWMA gain per measurement
  double max_horizon_s = 2.0;     // the horizons the predictor is prepared for
  // InputError naming the field (horizon.fixed_horizon_s, ...).
  void validate() const;
};

class HorizonTracker {
 public:
  HorizonTracker() : HorizonTracker(HorizonOptions{}) {}
  explicit HorizonTracker(const HorizonOptions& options);
  void reset();  // back to fixed_horizon_s, estimator emptied

  // One latency measurement of a telemetry sample (s); returns the horizon.
  // Fixed: counted by the estimator, the horizon unchanged.
  double on_latency(double latency_s);
  double horizon_s() const { return horizon_s_; }
  bool follows_link() const { return o_.policy != HorizonPolicy::fixed; }
  const HorizonOptions& options() const { return o_; }
  // The measurements less known_latency_s.
  const LatencyEstimator& estimator() const { return estimator_; }

 private:
  HorizonOptions o_;
  LatencyEstimator estimator_;
  double horizon_s_ = 0.0;
};

}  // namespace reckon::link
