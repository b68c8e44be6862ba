#pragma once
// One pass's rating as the station's two windows conduct it (issue 14 item
// 3): the pilot walks the RatingDialog (Cooper-Harper tree, the rating in
// its branch, the PIO tree, a comment) in the pilot's window; then the
// conductor reads the result beside the configuration and decides:
//   Enter  accept: the ratings are stored with the pass;
//   V      void and re-fly: then an optional reason typed, Enter voids
//          ("voided by the conductor: REASON"), Esc goes back;
//   Q      end the session after this pass (it stays complete, unrated).
// Who types where: with the conductor's panel shown, the pilot answers in
// the pilot's window and the verdict keys are taken from the panel only (a
// pilot's second Enter does not accept his own rating); without it (hidden,
// --no-conductor: a one-seat station) both come from either window.
// Fed SDL key codes and typed text (SDL_TEXTINPUT's UTF-8), apart from any
// window, so the routing is tested without one. The pilot's card never
// carries the configuration (delay, compensation, point label); the
// conductor's rows do.
//
// SDL reports a key as SDL_KEYDOWN and then, with text input on, as
// SDL_TEXTINPUT: the text right after a key taken as an answer ('y', '4',
// 'v') is that key's echo and is dropped, so it never lands in the comment
// or the void reason.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "conduct/pass_rating.h"
#include "station/conductor_view.h"
#include "station/rating_dialog.h"
#include "station/rating_handover.h"
#include "station/text_card.h"

namespace reckon::station {

enum class Seat { pilot_window, conductor_panel };

class RatingConversation {
 public:
  enum class Phase { pilot, conductor, void_reason, finished };
  explicit RatingConversation(conduct::FlownPass pass);

  Phase phase() const { return phase_; }
  // The comment or the void reason is being typed: SDL text input on.
  bool wants_text() const;
  // A key pressed (SDL_Keycode, SDL_Keymod): whether it meant something.
  // Keys with Ctrl, Alt or GUI held mean nothing here.
  bool key(std::int32_t sdl_keycode, std::uint16_t sdl_keymod, Seat from = Seat::pilot_window);
  // Text typed; only while wants_text(). Control characters are dropped.
  bool text(std::string_view utf8, Seat from = Seat::pilot_window);
  // Whether the conductor's panel is shown (true by default).
  void set_panel_shown(bool shown) { panel_shown_ = shown; }

  // Once finished: the verdict (with the dialog's answers when rated).
  const std::optional<RatingOutcome>& outcome() const { return outcome_; }
  const RatingDialog& dialog() const { return dialog_; }

  // The pilot's window: the question, its keys, the answers so far, the
  // comment. Nothing of the configuration.
  TextCard pilot_card() const;
  // The conductor's panel: the pass (configuration and measures), the
  // pilot's answers and ratings, the state and the conductor's keys.
  ConductorRating conductor_rating() const;

 private:
  bool heard(Seat from) const;  // whether a key from `from` counts in this phase
  bool pilot_key(std::int32_t sym);
  bool conductor_key(std::int32_t sym);
  void finish(conduct::PassVerdict v);

  conduct::FlownPass pass_;
  RatingDialog dialog_;
  Phase phase_ = Phase::pilot;
  bool panel_shown_ = true;
  std::string void_text_;
  char echo_ = 0;  // the character of the key just taken: its SDL_TEXTINPUT is dropped
  std::optional<RatingOutcome> outcome_;
};

// The reason recorded for a pass the conductor voided.
std::string conductor_void_reason(std::string_view typed);

}  // namespace reckon::station
