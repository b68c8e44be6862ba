#pragma once
// A TextCard onto a Dear ImGui draw list: a dark background over the whole
// window and the card's lines from the top, wrapped to the window's width,
// in the HUD's font at a size per style. Between passes the pilot's window
// shows this (the rating dialog) in place of the HUD.
#include "station/hud_draw.h"
#include "station/hud_geometry.h"
#include "station/hud_palette.h"
#include "station/text_card.h"

struct ImDrawList;

namespace reckon::station {

namespace card_palette {
inline constexpr Rgb kBackground{16, 18, 24};
inline constexpr Rgb kTitle{240, 240, 240};
inline constexpr Rgb kHeading{110, 190, 255};
inline constexpr Rgb kAnswer{200, 204, 210};
inline constexpr Rgb kQuestion{255, 230, 120};
inline constexpr Rgb kChoice{240, 240, 240};
inline constexpr Rgb kKeys{120, 220, 255};
inline constexpr Rgb kText{255, 255, 255};
inline constexpr Rgb kNote{255, 176, 0};
}  // namespace card_palette

void draw_text_card(ImDrawList& list, const HudGeometry& geometry, const TextCard& card, const HudFonts& fonts);

}  // namespace reckon::station
