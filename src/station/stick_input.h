#pragma once
// The pilot's stick (issue 13 item 5; thesis 4.3 and C.3: a longitudinal
// stick x_s sampled at 120 Hz). Reads the pitch axis of a joystick or
// gamepad through SDL's game-controller API (a known gamepad: its left stick
// Y) or joystick API (any other device: a chosen axis), applies the
// device's saved calibration (stick_calibration.h) and gives x_s, aft
// positive, in [-1, 1]. Without a device, or once it is unplugged, the
// keyboard (Up/Down arrows) or the mouse stands in (fallback_stick.h), and
// the stick comes back by itself when a device is plugged in.
//
// The trim shot (Appendix C.4.2): at the start of a run the stick position
// held in trim is recorded; the predictor works on x_s - trim
// (compensate::Trim::stick).
//
// sample() polls the device (SDL_JoystickUpdate) and needs no event loop,
// so a 120 Hz stick clock can run apart from the display's; joystick events
// are not queued, and the device is read even when another window (the
// conductor's panel) has the focus.
#include <memory>
#include <string>
#include <string_view>

#include "station/stick_calibration.h"

namespace reckon::station {

enum class StickSource { game_controller, joystick, keyboard, mouse };
std::string_view to_string(StickSource source);  // "game controller", "joystick", "keyboard", "mouse"

enum class StickFallback { keyboard, mouse };

struct StickOptions {
  std::string calibration_path = CalibrationStore::default_path();
  int device_index = 0;  // which connected device, in SDL's order
  StickFallback fallback = StickFallback::keyboard;
  double keyboard_slew_per_s = 2.0;
  double mouse_full_travel_fraction = 0.8;
  void validate() const;  // InputError naming the field
};

struct StickSample {
  double t_s = 0.0;         // the time given to sample()
  double stick = 0.0;       // x_s: -1 full forward .. +1 full aft, calibrated
  double raw_counts = 0.0;  // the device's axis reading (0 from a fallback)
  StickSource source = StickSource::keyboard;
};

class StickInput {
 public:
  // InputError for bad options or a malformed calibration file; a missing
  // device or joystick subsystem is not an error (the fallback is used and
  // status() says why).
  explicit StickInput(StickOptions options = {});
  ~StickInput();
  StickInput(const StickInput&) = delete;
  StickInput& operator=(const StickInput&) = delete;

  // Reads the stick now; t_s is the caller's clock (the loop's monotonic
  // time), recorded with the sample.
  StickSample sample(double t_s);

  StickSource source() const;
  bool device_connected() const;
  std::string device_name() const;  // empty without a device
  std::string device_guid() const;  // SDL's 32-hex-digit GUID, the calibration key
  const std::string& status() const;  // one line for the conductor

  // Calibration: raw_counts() reads the pitch axis as it is (for the
  // centre / full aft / full forward shots); set_calibration() applies a
  // (validated) calibration, save_calibration() stores it under the
  // device's GUID. InputError without a device.
  double raw_counts();
  const StickCalibration& calibration() const;
  void set_calibration(const StickCalibration& calibration);
  void save_calibration();

  // The trim shot: records and returns the current x_s.
  double trim_shot(double t_s);
  double trim() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reckon::station
