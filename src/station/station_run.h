#pragma once
// reckon-station's whole run (issue 13): the aircraft (in process, or a
// MAVLink vehicle over UDP), the passes, the pilot's display on the main
// thread and the loop on its own thread, the recording, the summary.
//
// Threads. With a window, the loop (stick at 120 Hz, plant, telemetry,
// estimator, predictor) runs on its own thread, paced to the wall clock, and
// hands each display frame to the main thread (frame_pipe.h), which draws
// the HUD and records the frame with its render time. The stick is read on
// the loop thread, so its clock does not depend on how long a frame takes
// to draw. Headless, the loop runs on the calling thread and records itself.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/experiment.h"
#include "station/conductor_view.h"
#include "station/frame_timing.h"
#include "station/station_options.h"

namespace reckon::station {

struct PassSummary {
  std::int64_t pass_id = 0;  // in the database (0 without one)
  double rmste_deg = 0, rmsde_deg = 0, percent_desired = 0, percent_adequate = 0;
  std::int64_t frames = 0, missed_frames = 0;
  double planned_delay_s = 0, achieved_delay_s = 0, link_lost_s = 0;
  double measured_latency_s = 0;  // the link's own latency (in process: the fixed downlink)
  bool pio = false, completed = true;
  bool diverged = false;  // |theta| passed 90 deg: no finite metrics, the pass is voided in the database
};

struct StationSummary {
  std::string source;           // "in-process utility-uav" | "uav 127.0.0.1:14591"
  std::string compensator;      // spec or "none"
  std::string task;
  int display_hz = 30;
  bool realtime = false;
  std::vector<PassSummary> passes;
  double planned_delay_s = 0;
  TimingSummary estimator_us, render_us, stick_to_display_ms, loop_late_ms;
  std::string db;
  std::string screenshot;
  std::string gl_renderer;
  std::string experiment_toml;  // in process: the experiment flown (`reckon simulate` takes it)
  // Remote vehicle only.
  double clock_offset_s = 0, round_trip_s = 0;
  std::int64_t telemetry_received = 0, datagrams_garbage = 0;
  std::vector<std::string> warnings;
  nlohmann::json session_report;  // --session: build-up results, progress (null otherwise)
};

// SIGINT and SIGTERM end the current pass at its next event (it is recorded
// as aborted) and the run after it.
void install_interrupt_handlers();
const std::atomic<bool>& interrupted();

// Flies the passes; InputError for bad options or input, DisplayUnavailable
// without a display when one is needed.
StationSummary run_station(const StationOptions& options);

// The --json document (passes, rmste_deg, rmsde_deg, frames, missed_frames,
// achieved_delay_s, link_lost_s, ...).
nlohmann::json summary_json(const StationSummary& s);

// Shared with the remote flight.
struct RecordingPlan;
RecordingPlan recording_plan(const StationOptions& o, const std::string& compensation, double planned_delay_s,
                             std::uint64_t seed, const nlohmann::json& settings);
nlohmann::json settings_json(const StationOptions& o);
ConductorConfiguration conductor_configuration(const StationOptions& o, const sim::Experiment& e);

}  // namespace reckon::station
