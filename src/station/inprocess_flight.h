#pragma once
// One pass of the in-process aircraft (issue 13 items 1, 3, 7): sim's
// Simulation::run driven through a sim::RunObserver. The plant, the delays,
// the telemetry, the compensator (estimator, predictor, washout, display law)
// and the metrics are the batch simulation's own objects; this observer only
// paces the run to the wall clock (real time), replaces the pilot model's
// stick by a person's (when one flies), and hands each display frame to the
// display or the recorder. With a pilot model and no pacing, the pass is
// `reckon simulate`'s run to the last bit.
#include <atomic>

#include "sim/engine.h"
#include "station/display_frame.h"
#include "station/frame_timing.h"
#include "station/station_recording.h"
#include "station/stick_input.h"

namespace reckon::station {

struct InProcessPassOptions {
  bool realtime = false;
  int pass = 1;                       // its number in the run
  StickInput* stick = nullptr;        // a person flies; null: the pilot model
  FrameSink* sink = nullptr;          // the display (or null)
  StationRecording* recording = nullptr;  // records frames itself when there is no display
  bool record_frames_here = false;     // true without a display thread
  bool show_predicted_bar = false;
  const std::atomic<bool>* stop = nullptr;   // set: the pass ends at the next event (the run ends)
  const std::atomic<bool>* abort = nullptr;  // set: the pass ends at the next event (the conductor's Esc)
  const std::atomic<bool>* paused = nullptr;  // set: the pass holds (real time: its clock stops)
  std::atomic<bool>* trim_request = nullptr;  // set: a trim shot at the next stick sample (cleared)
};

struct InProcessPassResult {
  sim::RunResult run;
  std::int64_t frames = 0;
  std::int64_t late_frames = 0;  // real time: the loop reached the frame more than one frame late
  double achieved_delay_s = 0;   // the added delay the frames achieved (N x frame)
  double link_lost_s = 0;
  double trim = 0;
  bool aborted = false;  // the conductor ended it
  TimingSeries estimator_us, loop_late_s;
};

class InProcessFlight : public sim::RunObserver {
 public:
  InProcessFlight(sim::Simulation& sim, InProcessPassOptions options);
  // Flies run `run_seed` (derive_seed(seed, 0, pass - 1), as reckon simulate).
  InProcessPassResult fly(std::uint64_t run_seed);

  bool before_events(double t_s) override;
  double stick(double t_s, double model_stick) override;
  void on_frame(const sim::FrameRecord& f) override;
  void on_telemetry(double t_s, double alpha_rad, double q_rad_s, double theta_rad) override;

 private:
  sim::Simulation& sim_;
  InProcessPassOptions o_;
  InProcessPassResult r_;
  double pass_duration_s_ = 0;
  double start_wall_s_ = 0, frame_s_ = 0, stick_wall_s_ = 0, downlink_s_ = 0, now_late_s_ = 0;
};

}  // namespace reckon::station
