#pragma once
// The symbology onto a Dear ImGui draw list: every symbol a filled,
// axis-aligned rectangle from layout_hud() (ImGui fills those without
// anti-aliased fringes, so a symbol's pixels carry exactly its colour), and
// text for LINK LOST and the message. Kept apart from the window and the
// GL context (hud_renderer.cc) so the picture is one idea in one file.
#include "station/hud_geometry.h"
#include "station/hud_state.h"

struct ImDrawList;
struct ImFont;

namespace reckon::station {

struct HudFonts {
  ImFont* large = nullptr;  // LINK LOST
  float large_px = 13.0f;
  ImFont* small = nullptr;  // the message
  float small_px = 13.0f;
};

void draw_hud(ImDrawList& list, const HudGeometry& geometry, const HudState& state, const HudFonts& fonts);

}  // namespace reckon::station
