#pragma once
// A card of text drawn full-window on a dark background in the pilot's
// window between passes (the rating dialog, issue 14 item 3), line by line
// in a style each. Only words: the card is what the pilot reads, so whoever
// fills it decides what the pilot may know (never the configuration).
#include <string>
#include <vector>

namespace reckon::station {

enum class CardStyle {
  title,     // large, at the top
  heading,   // a group: "Cooper-Harper", "PIO"
  answer,    // an answer given
  question,  // what is asked now: bright, larger
  choice,    // an option of the question (a rating and its words)
  keys,      // the keys the question takes
  text,      // the comment being typed
  note,      // a status line ("the conductor is reviewing the pass")
};

struct CardLine {
  std::string text;
  CardStyle style = CardStyle::note;
};

struct TextCard {
  std::vector<CardLine> lines;
  // Everything the card says, one line each: what a test reads.
  std::string all_text() const {
    std::string s;
    for (const CardLine& l : lines) s += l.text + "\n";
    return s;
  }
};

}  // namespace reckon::station
