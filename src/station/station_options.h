#pragma once
// What reckon-station is asked to fly (issue 13): the aircraft source, the
// experiment (task, added delay, compensator, pilot), timing, recording and
// the display. The CLI fills it; validate() names the flag of a bad value.
#include <cstdint>
#include <string>

namespace reckon::station {

enum class AircraftSource { in_process, uav };

struct StationOptions {
  // Aircraft: the in-process plant (catalogue name, aircraft TOML, or a
  // whole experiment TOML) or a MAVLink vehicle at uav ("HOST:PORT").
  std::string aircraft = "utility-uav";
  std::string model_file;       // an aircraft TOML (stability derivatives)
  std::string experiment_file;  // a `reckon simulate` experiment; task/delay/pilot flags then override nothing
  std::string uav;              // HOST:PORT: MANUAL_CONTROL goes there
  int port = 14550;             // telemetry is received here (--uav)
  double telemetry_hz = 130;    // the vehicle's nominal telemetry rate (--uav): the estimator's step
  // The experiment.
  std::string pilot;            // empty: a person flies the stick; neal-smith | crossover | ocm
  // An identification input (sim/identification_input.h spec,
  // "doublet:amplitude_deg=2,pulse_s=0.5,start_s=1"): flown open loop in
  // place of any stick, no pilot in the loop; empty: none.
  std::string input;
  double crossover_rad_s = 1.5;  // the crossover pilot's omega_c (a session pilot's "gain")
  std::string task = "1A";      // 1A | 1B | 2A | 2B (data/tasks/mil1797a-*.csv)
  double delay_s = 0.0;         // added delay, on top of the baseline (N whole frames)
  std::string compensator;      // compensate's grammar; empty: none
  double sigma_w_ft_s = 0.0;    // eq. 5.1 turbulence; 0: none
  double duration_s = 0.0;      // 0: the task's length
  std::uint64_t seed = 1;
  int passes = 1;
  // Timing.
  int display_hz = 30;
  int stick_hz = 120;
  bool headless = false;  // no pilot window; a pilot model flies
  bool realtime = false;  // headless in real time (always with --uav)
  // Recording and rendering.
  std::string db;          // session database; empty: nothing recorded
  int pilot_number = 1;    // research pilot number (1-9)
  double pilot_experience_hours = 0;
  int test_point = 0;      // WXYZ; 0: 1 1 pilot pass (e.g. 1111)
  std::string screenshot;  // PNG of the last frame drawn
  std::string video;       // GStreamer URI or pipeline for the out-front view
  int width_px = 1024, height_px = 768;
  bool conductor_panel = true;  // the conductor's window (not headless)
  int conductor_display = 0;    // the monitor it opens on (SDL's index)
  std::string panel_screenshot;  // PNG of the conductor's panel's last frame
  bool rating = true;  // with a window and --db: the rating dialog after each pass (--no-rating: none)
  std::string stick_calibration;  // calibration file; empty: the default
  std::string data_dir;           // data folder (tasks); empty: the default
  // A session file (conduct/session_file.h): the station flies its whole
  // test conduct into db; the points set task, delay, compensator, seed.
  std::string session;
  int session_pilot = 0;         // --rp: fly this research pilot's points only; 0: every pilot
  std::string session_aircraft;  // --aircraft given with --session: replaces the session's aircraft

  AircraftSource source() const { return uav.empty() ? AircraftSource::in_process : AircraftSource::uav; }
  // InputError naming the flag (--rate, --delay, ...) and the value.
  void validate() const;
};

}  // namespace reckon::station
