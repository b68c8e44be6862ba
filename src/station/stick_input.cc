#include "station/stick_input.h"

#include <SDL.h>

#include <cmath>

#include "common/error.h"
#include "station/fallback_stick.h"

namespace reckon::station {

std::string_view to_string(StickSource s) {
  switch (s) {
    case StickSource::game_controller: return "game controller";
    case StickSource::joystick: return "joystick";
    case StickSource::keyboard: return "keyboard";
    case StickSource::mouse: return "mouse";
  }
  return "?";
}

void StickOptions::validate() const {
  if (device_index < 0) throw InputError("stick.device_index", std::to_string(device_index), "must be >= 0");
  (void)KeyboardStick(keyboard_slew_per_s);           // InputError naming the slew
  (void)mouse_stick(0.0, 1.0, mouse_full_travel_fraction);  // and the mouse's travel
}

struct StickInput::Impl {
  StickOptions options;
  CalibrationStore store;
  bool subsystem = false;
  SDL_GameController* controller = nullptr;
  SDL_Joystick* joystick = nullptr;  // the controller's own, or a plain joystick
  std::string name, guid, status;
  StickCalibration calibration;
  KeyboardStick keyboard;
  double trim = 0.0;

  explicit Impl(StickOptions o)
      : options(std::move(o)), store(options.calibration_path), keyboard(options.keyboard_slew_per_s) {}

  StickSource fallback_source() const {
    return options.fallback == StickFallback::mouse ? StickSource::mouse : StickSource::keyboard;
  }
  std::string fallback_text() const {
    return options.fallback == StickFallback::mouse ? "mouse (pointer height)" : "keyboard (Up/Down arrows)";
  }

  void close() {
    if (controller) SDL_GameControllerClose(controller);
    else if (joystick) SDL_JoystickClose(joystick);
    controller = nullptr;
    joystick = nullptr;
  }

  // Opens the chosen device when one is there; true when it is open.
  bool try_open() {
    if (!subsystem || SDL_NumJoysticks() <= options.device_index) return false;
    const int i = options.device_index;
    if (SDL_IsGameController(i)) {
      controller = SDL_GameControllerOpen(i);
      joystick = controller ? SDL_GameControllerGetJoystick(controller) : nullptr;
    } else {
      joystick = SDL_JoystickOpen(i);
    }
    if (!joystick) {
      status = std::string("stick ") + std::to_string(i) + " cannot be opened (" + SDL_GetError() + "); " + fallback_text();
      close();
      return false;
    }
    char text[33] = {};
    SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(joystick), text, sizeof text);
    guid = text;
    const char* n = controller ? SDL_GameControllerName(controller) : SDL_JoystickName(joystick);
    name = n ? n : "unnamed stick";
    const auto saved = store.find(guid);
    calibration = saved.value_or(StickCalibration{});
    const int axes = controller ? static_cast<int>(SDL_CONTROLLER_AXIS_MAX) : SDL_JoystickNumAxes(joystick);
    if (calibration.axis >= axes) {
      const std::string why = "is not an axis of " + name + " (it has " + std::to_string(axes) + ")";
      close();
      throw InputError(store.path() + ": devices." + guid + ".axis", std::to_string(calibration.axis), why);
    }
    status = name + " (" + std::string(to_string(source())) + ", " + (saved ? "calibrated" : "not calibrated: defaults") + ")";
    return true;
  }

  StickSource source() const {
    if (controller) return StickSource::game_controller;
    if (joystick) return StickSource::joystick;
    return fallback_source();
  }

  double read_counts() const {
    if (controller)
      return SDL_GameControllerGetAxis(controller, static_cast<SDL_GameControllerAxis>(calibration.axis));
    return SDL_JoystickGetAxis(joystick, calibration.axis);
  }
};

StickInput::StickInput(StickOptions options) {
  options.validate();
  impl_ = std::make_unique<Impl>(std::move(options));
  Impl& m = *impl_;
  // The stick is read while the conductor's window has the focus.
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
  m.subsystem = SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) == 0;
  if (!m.subsystem) {
    m.status = std::string("no joystick support (") + SDL_GetError() + "); " + m.fallback_text();
    return;
  }
  // Polled, not queued: nobody need drain joystick events.
  SDL_JoystickEventState(SDL_IGNORE);
  SDL_GameControllerEventState(SDL_IGNORE);
  SDL_JoystickUpdate();
  if (!m.try_open() && m.status.empty()) m.status = "no stick connected; " + m.fallback_text();
}

StickInput::~StickInput() {
  impl_->close();
  if (impl_->subsystem) SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

StickSample StickInput::sample(double t_s) {
  Impl& m = *impl_;
  if (m.subsystem) SDL_JoystickUpdate();
  if (m.joystick && !SDL_JoystickGetAttached(m.joystick)) {
    m.status = "stick unplugged: " + m.name + "; " + m.fallback_text() + " until it is back";
    m.close();
    m.keyboard.reset();
  }
  if (!m.joystick && m.try_open()) m.keyboard.reset();

  StickSample s;
  s.t_s = t_s;
  s.source = m.source();
  if (m.joystick) {
    s.raw_counts = m.read_counts();
    s.stick = m.calibration.apply(s.raw_counts);
  } else if (m.options.fallback == StickFallback::mouse) {
    int y = 0, h = 0, w = 0;
    SDL_Window* focus = SDL_GetMouseFocus();
    SDL_GetMouseState(nullptr, &y);
    if (focus) SDL_GetWindowSize(focus, &w, &h);
    s.stick = focus && h > 0 ? mouse_stick(y + 0.5, h, m.options.mouse_full_travel_fraction) : 0.0;
  } else {
    const Uint8* keys = SDL_GetKeyboardState(nullptr);
    s.stick = m.keyboard.step(keys[SDL_SCANCODE_DOWN] != 0, keys[SDL_SCANCODE_UP] != 0, t_s);
  }
  return s;
}

StickSource StickInput::source() const { return impl_->source(); }
bool StickInput::device_connected() const { return impl_->joystick != nullptr; }
std::string StickInput::device_name() const { return impl_->joystick ? impl_->name : ""; }
std::string StickInput::device_guid() const { return impl_->joystick ? impl_->guid : ""; }
const std::string& StickInput::status() const { return impl_->status; }

double StickInput::raw_counts() {
  Impl& m = *impl_;
  if (!m.joystick) throw InputError("stick", "none", "no stick is connected to calibrate (" + m.status + ")");
  SDL_JoystickUpdate();
  return m.read_counts();
}

const StickCalibration& StickInput::calibration() const { return impl_->calibration; }

void StickInput::set_calibration(const StickCalibration& calibration) {
  Impl& m = *impl_;
  if (!m.joystick) throw InputError("stick", "none", "no stick is connected to calibrate (" + m.status + ")");
  calibration.validate();
  const int axes = m.controller ? static_cast<int>(SDL_CONTROLLER_AXIS_MAX) : SDL_JoystickNumAxes(m.joystick);
  if (calibration.axis >= axes)
    throw InputError("calibration.axis", std::to_string(calibration.axis),
                     "is not an axis of " + m.name + " (it has " + std::to_string(axes) + ")");
  m.calibration = calibration;
}

void StickInput::save_calibration() {
  Impl& m = *impl_;
  if (!m.joystick) throw InputError("stick", "none", "no stick is connected whose calibration to save");
  m.store.put(m.guid, m.name, m.calibration);
  m.store.save();
  m.status = m.name + " (" + std::string(to_string(m.source())) + ", calibrated)";
}

double StickInput::trim_shot(double t_s) {
  impl_->trim = sample(t_s).stick;
  return impl_->trim;
}

double StickInput::trim() const { return impl_->trim; }

}  // namespace reckon::station
