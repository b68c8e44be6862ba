#pragma once
// SDL's one event queue, read once per display frame and routed by window:
// with the pilot's HUD and the conductor's panel open, whichever window
// read the queue would otherwise eat the other's events.
//
//  - Closing the pilot's window (or SDL_QUIT: the window manager, Ctrl-C
//    in the terminal) ends the run: ConductorCommand::end_run.
//  - Closing the conductor's panel only hides it; F1 shows it again.
//  - The conductor's keys, typed in either window (the panel may be hidden,
//    or on the pilot's keyboard in a one-seat setup), come back as commands
//    for the loop: F1 toggle_panel (already done by the pump, reported for
//    the log), Space start_pause, Esc abort (the pass, not the run),
//    T trim_shot (Appendix C.4.2). Held keys' auto-repeat is ignored; the
//    arrow keys are left to the keyboard stick (StickInput reads them).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace reckon::station {

class HudRenderer;
class ConductorPanel;

enum class ConductorCommand { none, toggle_panel, start_pause, abort, trim_shot, end_run };
std::string_view to_string(ConductorCommand command);  // "none", "toggle panel", "start/pause", ...

// The command for a key pressed (an SDL_Keycode and its SDL_Keymod): none
// for keys that are not the conductor's, or with Ctrl, Alt or GUI held.
ConductorCommand command_for_key(std::int32_t sdl_keycode, std::uint16_t sdl_keymod);

// A key or typed text for the rating dialog (issue 14 item 3), while the
// pump captures typing.
struct TypedInput {
  bool is_text = false;
  std::int32_t keycode = 0;  // SDL_Keycode (a key)
  std::uint16_t keymod = 0;  // SDL_Keymod
  std::string text;          // SDL_TEXTINPUT's UTF-8 (text)
  bool from_panel = false;   // typed in the conductor's panel
};

class EventPump {
 public:
  // The windows must outlive the pump; `panel` may be null (no panel).
  explicit EventPump(HudRenderer& hud, ConductorPanel* panel = nullptr);

  // Reads every pending event, gives each to its window (HudRenderer /
  // ConductorPanel::handle_event) and returns the commands, in the order
  // typed; empty on most frames. The vector is reused: no allocation per frame.
  const std::vector<ConductorCommand>& pump();
  bool run_ended() const { return run_ended_; }  // end_run has been reported

  // While the rating dialog is up, the keys (auto-repeat only for
  // Backspace) and typed text are the dialog's: pump() leaves them in
  // typed(), in order, and they are not the conductor's commands (a Space or
  // a 't' in a comment must not pause or take a trim shot). F1 and closing
  // the pilot's window still work.
  void capture_typing(bool on) { capture_ = on; }
  const std::vector<TypedInput>& typed() const { return typed_; }

 private:
  HudRenderer& hud_;
  ConductorPanel* panel_;
  std::vector<ConductorCommand> commands_;
  std::vector<TypedInput> typed_;
  bool run_ended_ = false;
  bool capture_ = false;
};

}  // namespace reckon::station
