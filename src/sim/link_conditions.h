#pragma once
// A time-varying link for a run (issue 7 items 7-8): the downlink's added
// delay as a schedule, telemetry dropouts, and how the predictor's horizon
// is set. The sim cannot see the link module (DESIGN.md arrows); the
// command line turns a link::DelayProfile into a DelaySchedule.
//
// What the engine does with it (engine.h): each telemetry sample taken at
// s arrives at s + downlink_s + d(s), d from the schedule evaluated at the
// telemetry rate; samples arriving inside a dropout are lost. Each display
// frame shows the newest sample that has arrived (time stamps: a late,
// overtaken sample is discarded, as a ground station does), so the data
// shown is t - s old. A frame with no newer sample is stale: the predictor
// holds its last good state (compensator.h, StationFrame::fresh). After
// link_timeout_s of silence the link is lost: the display freezes on the
// last shown pitch and the run records "link lost" until a sample arrives.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace reckon::sim {

// Piecewise-linear delay against time: (t_s, delay_s) points with
// non-decreasing times; two points at one time make a jump (the later
// value holds from that time on). Constant before the first and after the
// last point.
class DelaySchedule {
 public:
  DelaySchedule() = default;
  // InputError naming `field` for an empty table, decreasing times, or a
  // negative / non-finite delay.
  DelaySchedule(std::vector<std::pair<double, double>> points, const std::string& field = "link.delay");
  bool empty() const { return points_.empty(); }
  double at(double t_s) const;  // any time (binary search)
  double max_s() const;
  // Time average over [t0, t1] (exact for the piecewise-linear table).
  double mean_s(double t0_s, double t1_s) const;
  const std::vector<std::pair<double, double>>& points() const { return points_; }

  // Evaluation at non-decreasing times without search (the step loop).
  class Cursor {
   public:
    Cursor() = default;
    explicit Cursor(const DelaySchedule* s) : s_(s) {}
    double at(double t_s);
    void reset() { i_ = 0; }

   private:
    const DelaySchedule* s_ = nullptr;
    std::size_t i_ = 0;
  };

 private:
  std::vector<std::pair<double, double>> points_;
};

struct Interval {
  double start_s = 0, end_s = 0;  // [start, end)
};

enum class HorizonPolicy {
  fixed,     // tau = fixed_horizon_s (or the schedule's time average) all run
  tracking,  // tau = smoothed measured latency - the known fixed downlink part
  oracle,    // tau = the true age of the shown sample - downlink_s (a bound, not a station)
};
std::string to_string(HorizonPolicy p);
HorizonPolicy horizon_policy_from_string(const std::string& field, const std::string& text);

struct LinkConditions {
  DelaySchedule added_delay;       // the downlink's added delay; empty: delays.additional_s, constant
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

  bool active() const { return !added_delay.empty() || !dropouts.empty(); }
  void validate() const;
};

}  // namespace reckon::sim
