#pragma once
// The conductor panel's text: a ConductorView turned into titled sections
// of (label, value) rows and the warning lines, exactly as ConductorPanel
// draws them. Kept apart from the drawing so what the conductor reads is
// tested as strings, without a display.
#include <string>
#include <vector>

#include "station/conductor_view.h"

namespace reckon::station {

// How a row is drawn: normal (white), caution (amber: the conductor should
// look, e.g. waiting for the link, paused), alarm (red: a lost link, missed
// frames, dropped samples, a recorder error).
enum class Emphasis { normal, caution, alarm };

struct PanelRow {
  std::string label;
  std::string value;
  Emphasis emphasis = Emphasis::normal;
};

struct PanelSection {
  std::string title;
  std::vector<PanelRow> rows;
};

struct PanelText {
  std::vector<std::string> warnings;  // the view's warnings, in order; drawn in red above the sections
  std::vector<PanelSection> sections;  // Configuration, Pass, Link, Frame timing, Stick, Recorder, Score
  std::vector<PanelSection> rating;    // "Rating" while a pass is rated (drawn above the sections), else empty
};

// Non-finite numbers print as "--" (a loop must never crash the panel).
PanelText format_conductor_view(const ConductorView& view);

// The same text as lines, "warning: ..." first, then "Title / label: value"
// (the rating's first),
// for a log or a test.
std::vector<std::string> panel_lines(const PanelText& text);

}  // namespace reckon::station
