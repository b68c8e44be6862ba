#pragma once
// One display frame as the station shows and records it (issue 13 items 3,
// 6): what the loop thread hands to the display thread, or straight to the
// recorder when there is no window. Angles in rad with the trim removed,
// times in s; the pass clock starts at 0 at the pass's first event.
#include <atomic>
#include <cstdint>
#include <limits>

namespace reckon::station {

struct DisplayFrame {
  int pass = 1;                 // pass number (1, 2, ...) of this run
  std::int64_t index = 0;       // display frame number within the pass
  double t_s = 0;               // pass clock
  double due_wall_s = 0;        // monotonic time the frame is due (real time), 0 otherwise
  double theta_T_rad = 0;       // pitch task bars
  double theta_D_rad = 0;       // delayed pitch: the boresight's
  double theta_pred_rad = 0;    // the prediction before the washout
  double theta_shown_rad = 0;   // the steering bar's pitch (eq. 4.14-4.15)
  double alpha_D_rad = 0, q_D_rad_s = 0;
  double stick = 0;             // stick flown (pilot's sign, aft +)
  double elevator_rad = 0;
  double latency_s = 0;         // the link latency (age of the shown data) in use
  double horizon_s = 0;         // the predictor's horizon
  double estimator_us = 0;      // estimator-and-predictor time of this frame
  double loop_late_s = 0;       // how late the loop thread reached the frame's time (real time)
  double stick_wall_s = 0;      // monotonic time of the stick sample this frame carries (0: a model's)
  double pass_duration_s = 0;   // the pass's planned length
  // A remote vehicle's link (NaN / 0 for the in-process aircraft).
  double clock_offset_s = std::numeric_limits<double>::quiet_NaN();
  double round_trip_s = std::numeric_limits<double>::quiet_NaN();
  std::int64_t telemetry_received = 0, garbage_dropped = 0;
  int link_losses = 0;
  bool remote = false;
  bool stale = false;           // no fresh telemetry this frame
  bool link_lost = false;
  bool show_predicted_bar = false;
};

// The conductor's commands from the display thread to the loop thread.
struct StationControls {
  std::atomic<bool> stop{false};          // end the run (the pilot's window was closed)
  std::atomic<bool> abort_pass{false};    // Esc: end this pass, go on with the next
  std::atomic<bool> paused{false};        // Space: hold the in-process pass (the clock stops)
  std::atomic<bool> trim_request{false};  // T: a new trim shot at the next stick sample
};

// Where the loop hands its frames.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void on_frame(const DisplayFrame& f) = 0;
};

}  // namespace reckon::station
