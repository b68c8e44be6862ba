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

// `synthetic_scene` false: the out-front video is already on the list (the
// renderer's background), so the sky, ground and horizon line are left out;
// the camera shows the real horizon. The symbology is the same either way.
void draw_hud(ImDrawList& list, const HudGeometry& geometry, const HudState& state, const HudFonts& fonts,
              bool synthetic_scene = true);

}  // namespace reckon::station
