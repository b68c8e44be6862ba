#pragma once
// Stick calibration (issue 13 item 5): a device's raw axis counts to the
// pilot's stick x_s, a fraction of full travel from -1 (full forward) to +1
// (full aft), aft positive as every --aircraft model takes it
// (airframe/aircraft.h: stick_unit "1").
//
// The pilot holds the stick at centre, full aft and full forward; the counts
// read there are the calibration. Each side of the centre is scaled on its
// own, so a stick whose aft travel reads fewer counts than its forward
// travel, or whose axis counts fall as it is pulled, still gives +1 at full
// aft and -1 at full forward. Past the calibrated stops the value stays at
// +/-1 (the stick's own travel limit). A dead zone of fraction d about the
// centre gives 0, and the rest is rescaled so the map stays continuous:
//
//   v = (raw - centre) / (aft - centre)        on the aft side, in [0, 1]
//   v = -(raw - centre) / (forward - centre)   on the forward side, in [-1, 0]
//   x_s = sign(v) max(0, |v| - d) / (1 - d)
//
// Calibrations are kept per device GUID in a small JSON file, so a station
// with several sticks finds each one's calibration again.
#include <map>
#include <optional>
#include <string>

namespace reckon::station {

struct StickCalibration {
  double centre_counts = 0.0;
  double aft_counts = 32767.0;       // SDL: a game controller's LEFTY reads + when pulled
  double forward_counts = -32768.0;
  double dead_zone = 0.03;           // fraction of travel; an uncalibrated gamepad jitters about 1-2 %
  int axis = 1;                      // the joystick axis of pitch (SDL joystick API)

  // InputError naming the field: non-finite counts, aft and forward not on
  // opposite sides of the centre, dead zone outside [0, 0.5], axis < 0.
  void validate() const;
  // The pilot's stick x_s for a raw reading (see the header comment).
  double apply(double raw_counts) const;
};

// The calibrations of every device a station has seen: a JSON file
//   {"version": 1, "devices": {"<guid>": {"name": ..., "axis": 1,
//    "centre_counts": ..., "aft_counts": ..., "forward_counts": ..., "dead_zone": ...}}}
class CalibrationStore {
 public:
  // Reads `path` when it exists (InputError naming the path and the field
  // for a malformed file); an absent file is an empty store.
  explicit CalibrationStore(std::string path);
  std::optional<StickCalibration> find(const std::string& guid) const;
  void put(const std::string& guid, const std::string& name, const StickCalibration& calibration);
  // Writes the file (its folder is made when missing); InputError naming the
  // path when it cannot be written.
  void save() const;
  const std::string& path() const { return path_; }

  // $XDG_CONFIG_HOME/reckon/sticks.json, else $HOME/.config/reckon/sticks.json.
  static std::string default_path();

 private:
  struct Entry {
    std::string name;
    StickCalibration calibration;
  };
  std::string path_;
  std::map<std::string, Entry> devices_;
};

}  // namespace reckon::station
