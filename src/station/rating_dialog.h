#pragma once
// The rating dialog after a pass (issue 14 item 3), as a keyboard-only
// state machine independent of the window it is drawn in: the
// Cooper-Harper tree, the rating within its branch, the PIO tree, then a
// free-text comment. Keys: y / n answer a question; 1-9 and 0 (= 10) pick
// a Cooper-Harper rating, only inside the branch; Backspace goes back one
// question (or deletes a character of the comment, a whole UTF-8
// sequence, as SDL's text input gives it); Enter ends the
// comment. The finished result passes check_cooper_harper and check_pio.
#include <string>
#include <vector>

#include "station/rating_scales.h"

namespace reckon::station {

// Removes the last character (one UTF-8 sequence) of `s`, if any.
void pop_utf8(std::string& s);

struct RatingResult {
  CooperHarperAnswers ch;
  int cooper_harper = 0;
  PioAnswers pio;
  int pio_rating = 0;
  std::string comment;
};

class RatingDialog {
 public:
  enum class Step {
    ch_controllable, ch_adequate, ch_satisfactory, ch_rating,
    pio_divergent_entering, pio_oscillations, pio_divergent, pio_undesirable, pio_task,
    comment, done
  };
  RatingDialog() = default;
  Step step() const { return step_; }
  bool done() const { return step_ == Step::done; }
  // The question or instruction of the current step, and the keys it takes.
  std::string prompt() const;
  std::string keys() const;
  // One key (a character; '\b' Backspace, '\n' Enter). false when the key
  // means nothing at this step (it is ignored).
  bool key(char c);
  // The answers so far; InputError until done().
  const RatingResult& result() const;
  // The answers given so far, done or not (the pilot's window lists them).
  const RatingResult& answers() const { return r_; }

 private:
  void answer(bool yes);
  void back();
  Step step_ = Step::ch_controllable;
  std::vector<Step> history_;
  RatingResult r_;
};

}  // namespace reckon::station
