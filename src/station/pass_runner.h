#pragma once
// What the in-process and the remote flight share around their passes: the
// person's stick, the pilot's display (with the conductor's panel), the
// newest frame for a headless screenshot, the end of a pass in the
// database, and the two threads (the loop flies, the display draws).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/experiment.h"
#include "station/display_frame.h"
#include "station/frame_pipe.h"
#include "station/inprocess_flight.h"
#include "station/pilot_display.h"
#include "station/station_options.h"
#include "station/station_recording.h"
#include "station/station_run.h"
#include "station/stick_input.h"

namespace reckon::station {

// Keeps the newest frame (for a headless --screenshot) and passes each on
// to `next` (the display's pipe, or nothing).
class LastFrame : public FrameSink {
 public:
  explicit LastFrame(FrameSink* next = nullptr) : next_(next) {}
  void on_frame(const DisplayFrame& f) override {
    frame = f;
    any = true;
    if (next_) next_->on_frame(f);
  }
  DisplayFrame frame;
  bool any = false;

 private:
  FrameSink* next_;
};

// The person's stick when no pilot model flies (null otherwise); a missing
// device is a warning (the keyboard stands in).
std::unique_ptr<StickInput> make_person_stick(const StationOptions& o, std::vector<std::string>& warnings);

// The pilot's window and the conductor's panel, unless headless (null).
std::unique_ptr<PilotDisplay> make_pilot_display(const StationOptions& o, const sim::Experiment& e,
                                                 const StickInput* stick, StationRecording* recording);

// An in-process pass's summary (metrics in degrees, frames, delays); the
// caller sets pass_id and completed.
PassSummary in_process_pass_summary(const InProcessPassResult& r, double planned_delay_s, double downlink_s);

// Ends the open pass in the database: aborted ones noted, diverged ones voided.
void record_pass_end(StationRecording& recording, const PassSummary& ps);

// Runs fly() on a loop thread while `display` draws on this one (the pipe
// is closed when fly() returns, and an exception in either ends both and
// is rethrown), or fly() here without a display. Then the display's
// figures go into the summary and the screenshots are written: the last
// frame drawn, or headless `last` drawn offscreen.
void run_passes(const StationOptions& o, PilotDisplay* display, FramePipe& pipe, StationControls& controls,
                const std::function<void()>& fly, const LastFrame& last, StationSummary& sum);

}  // namespace reckon::station
