#include "station/event_pump.h"

#include <SDL.h>

#include "station/conductor_panel.h"
#include "station/hud_renderer.h"

namespace reckon::station {
namespace {

// The window an event belongs to; 0 for those of no window (SDL_QUIT,
// joystick, controller, device hot-plug).
Uint32 window_of(const SDL_Event& e) {
  switch (e.type) {
    case SDL_WINDOWEVENT: return e.window.windowID;
    case SDL_KEYDOWN:
    case SDL_KEYUP: return e.key.windowID;
    case SDL_TEXTEDITING: return e.edit.windowID;
    case SDL_TEXTINPUT: return e.text.windowID;
    case SDL_MOUSEMOTION: return e.motion.windowID;
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP: return e.button.windowID;
    case SDL_MOUSEWHEEL: return e.wheel.windowID;
    default: return 0;
  }
}

}  // namespace

std::string_view to_string(ConductorCommand command) {
  switch (command) {
    case ConductorCommand::none: return "none";
    case ConductorCommand::toggle_panel: return "toggle panel";
    case ConductorCommand::start_pause: return "start/pause";
    case ConductorCommand::abort: return "abort";
    case ConductorCommand::trim_shot: return "trim shot";
    case ConductorCommand::end_run: return "end run";
  }
  return "?";
}

ConductorCommand command_for_key(std::int32_t sdl_keycode, std::uint16_t sdl_keymod) {
  if (sdl_keymod & (KMOD_CTRL | KMOD_ALT | KMOD_GUI)) return ConductorCommand::none;
  switch (sdl_keycode) {
    case SDLK_F1: return ConductorCommand::toggle_panel;
    case SDLK_SPACE: return ConductorCommand::start_pause;
    case SDLK_ESCAPE: return ConductorCommand::abort;
    case SDLK_t: return ConductorCommand::trim_shot;
    default: return ConductorCommand::none;
  }
}

EventPump::EventPump(HudRenderer& hud, ConductorPanel* panel) : hud_(hud), panel_(panel) {
  commands_.reserve(16);
  typed_.reserve(16);
}

const std::vector<ConductorCommand>& EventPump::pump() {
  commands_.clear();
  typed_.clear();
  auto report = [&](ConductorCommand c) {
    if (c == ConductorCommand::end_run) {
      if (run_ended_) return;  // once
      run_ended_ = true;
    }
    commands_.push_back(c);
  };
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    const Uint32 id = window_of(e);
    if (id != 0 && id == hud_.window_id()) {
      if (hud_.handle_event(e)) report(ConductorCommand::end_run);
    } else if (id != 0 && panel_ && id == panel_->window_id()) {
      panel_->handle_event(e);  // a close request hides it
    }
    if (e.type == SDL_QUIT) report(ConductorCommand::end_run);
    if (capture_) {
      const bool in_panel = id != 0 && panel_ && id == panel_->window_id();
      if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_F1 && e.key.repeat == 0) {
        if (panel_) panel_->toggle();
        report(ConductorCommand::toggle_panel);
      } else if (e.type == SDL_KEYDOWN && (e.key.repeat == 0 || e.key.keysym.sym == SDLK_BACKSPACE)) {
        typed_.push_back({false, e.key.keysym.sym, e.key.keysym.mod, {}, in_panel});
      } else if (e.type == SDL_TEXTINPUT) {
        typed_.push_back({true, 0, 0, e.text.text, in_panel});
      }
      continue;
    }
    if (e.type == SDL_KEYDOWN && e.key.repeat == 0) {
      const ConductorCommand c = command_for_key(e.key.keysym.sym, e.key.keysym.mod);
      if (c == ConductorCommand::toggle_panel && panel_) panel_->toggle();
      if (c != ConductorCommand::none) report(c);
    }
  }
  return commands_;
}

}  // namespace reckon::station
