#pragma once
// Everything the flight-test conductor sees (issue 13 items 3, 4 and 10),
// filled by the station loop once per display frame and drawn by
// ConductorPanel. The pilot's HUD never shows any of it: the configuration
// (added delay, compensation on or off) must stay hidden from the pilot,
// as in the thesis's blind evaluations (Section 5.1).
//
// A plain struct: the loop writes its fields, format_conductor_view()
// (conductor_text.h) turns it into the panel's text. Units are in the field
// names; a std::optional left empty is "not measured yet" and shows as "--".
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "link/link_monitor.h"

namespace reckon::station {

struct ConductorConfiguration {
  std::string aircraft;      // the --aircraft name or --model file
  std::string uav_endpoint;  // --uav HOST:PORT; empty: the in-process plant
  std::string compensator;   // the --compensator spec; empty: none
  std::string task;          // "1A", "1B", "2A", "2B"
  double planned_added_delay_s = 0.0;  // the buffered added delay (N frames) or the relay's
  double display_rate_hz = 30.0;
  std::string test_point;    // a session's point: "1214 (matrix), RP1, 3 of 11"; empty outside a session
};

enum class PassPhase { ready, running, paused, finished };

struct ConductorPass {
  int pass_number = 0;      // 1, 2, ... within the session; 0 before the first
  std::string test_point;   // e.g. "TP 4" (the matrix's name for this configuration)
  double t_s = 0.0;         // time into the pass
  double duration_s = 0.0;  // the pass's planned length
  PassPhase phase = PassPhase::ready;
};

struct ConductorLink {
  // Empty: the in-process plant, no link. Otherwise link::LinkMonitor's
  // state: waiting (nothing received yet), alive, lost.
  std::optional<link::LinkState> state;
  std::optional<double> latency_s;       // measured one-way delay of the telemetry
  std::optional<double> clock_offset_s;  // vehicle clock - station clock (TIMESYNC)
  std::optional<double> round_trip_s;    // TIMESYNC round trip
  double horizon_s = 0.0;                // prediction horizon in use (latency + added delay)
  double time_lost_s = 0.0;              // total time in "link lost" this pass
  int losses = 0;                        // alive -> lost transitions this pass
  std::uint64_t packets_received = 0;
  std::uint64_t garbage_dropped = 0;     // bytes or frames the decoder threw away
};

// One per-frame duration summarised over the run so far.
struct FrameTimeSummary {
  double last_us = 0.0;
  double median_us = 0.0;
  double max_us = 0.0;
};

struct ConductorTiming {
  std::int64_t frames = 0;
  std::int64_t missed_frames = 0;       // frames that missed their display deadline
  FrameTimeSummary estimator_predictor;  // the estimator update(s) and the prediction
  FrameTimeSummary render;               // HudRenderer::draw
};

struct ConductorStick {
  std::string source;       // to_string(StickSource): "game controller", "joystick", "keyboard", "mouse"
  std::string device_name;  // empty without a device
  std::string status;       // StickInput::status()
  double x_s = 0.0;         // -1 full forward .. +1 full aft
  double trim = 0.0;        // the trim shot's x_s (Appendix C.4.2)
};

struct ConductorRecorder {
  std::string path;  // the session database; empty: not recording
  std::int64_t committed_samples = 0;
  std::int64_t queued_samples = 0;
  std::int64_t dropped_samples = 0;
  bool writing = false;
  std::string last_error;  // empty: none
};

struct ConductorScore {
  std::optional<double> rmste_deg;  // RMS tracking error of the pass so far (eq. F.1)
  double desired_percent = 0.0;     // of the pass's time inside +/- 5 mil
  double adequate_percent = 0.0;    // inside +/- 10 mil
};

// The pass just flown while it is rated (issue 14 item 3): what the pilot
// has answered so far, then the result beside the configuration, and the
// conductor's keys. Shown at the top of the panel; empty while flying.
struct ConductorRating {
  std::string state;                   // what is awaited: the pilot, or the conductor and his keys
  bool awaiting_conductor = false;     // drawn amber: the conductor must act
  std::vector<std::pair<std::string, std::string>> rows;  // label, value
};

struct ConductorView {
  ConductorConfiguration configuration;
  ConductorPass pass;
  ConductorLink link;
  ConductorTiming timing;
  ConductorStick stick;
  ConductorRecorder recorder;
  ConductorScore score;
  std::optional<ConductorRating> rating;  // between passes, while the pass is rated
  // One line each, newest last, shown in red at the top of the panel:
  // "stick unplugged: keyboard fallback", "no telemetry from 127.0.0.1:14591 for 5 s", ...
  std::vector<std::string> warnings;
};

}  // namespace reckon::station
