#include "station/card_draw.h"

#include <imgui.h>

#include <algorithm>

#include "station/hud_palette.h"

namespace reckon::station {
namespace {

ImU32 colour(Rgb c) { return IM_COL32(c.r, c.g, c.b, 255); }

struct Look {
  float scale;   // of the small font's size
  float indent;  // ems
  float before;  // space above, ems
  Rgb colour;
};

Look look(CardStyle s) {
  using namespace card_palette;
  switch (s) {
    case CardStyle::title: return {1.6f, 0.0f, 0.0f, kTitle};
    case CardStyle::heading: return {1.0f, 0.0f, 0.7f, kHeading};
    case CardStyle::answer: return {0.9f, 1.0f, 0.1f, kAnswer};
    case CardStyle::question: return {1.25f, 0.0f, 0.8f, kQuestion};
    case CardStyle::choice: return {1.0f, 1.0f, 0.2f, kChoice};
    case CardStyle::keys: return {0.9f, 0.0f, 0.6f, kKeys};
    case CardStyle::text: return {1.0f, 1.0f, 0.2f, kText};
    case CardStyle::note: return {1.0f, 0.0f, 0.8f, kNote};
  }
  return {1.0f, 0.0f, 0.0f, kText};
}

}  // namespace

void draw_text_card(ImDrawList& list, const HudGeometry& g, const TextCard& card, const HudFonts& fonts) {
  const float w = static_cast<float>(g.width_px), h = static_cast<float>(g.height_px);
  list.AddRectFilled(ImVec2(0, 0), ImVec2(w, h), colour(card_palette::kBackground));
  ImFont* font = fonts.small;
  const float em = fonts.small_px;
  const float margin = std::max(8.0f, 0.05f * w);
  float y = margin;
  for (const CardLine& line : card.lines) {
    const Look k = look(line.style);
    const float size = k.scale * em;
    y += k.before * em;
    const float x = margin + k.indent * em;
    const float wrap = std::max(1.0f, w - margin - x);
    const char* b = line.text.c_str();
    const char* e = b + line.text.size();
    list.AddText(font, size, ImVec2(x, y), colour(k.colour), b, e, wrap);
    y += font->CalcTextSizeA(size, w, wrap, b, e).y + 0.15f * em;
  }
}

}  // namespace reckon::station
