#include "station/hud_draw.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "station/hud_palette.h"

namespace reckon::station {
namespace {

ImU32 colour(Rgb c) { return IM_COL32(c.r, c.g, c.b, 255); }

// Rows far outside the window are pinned a window's height beyond it: they
// draw nothing there, and float coordinates stay well inside their precision.
double pin(double row, double height) { return std::clamp(row, -height, 2.0 * height); }

void fill(ImDrawList& list, Span cols, Span rows, Rgb c) {
  list.AddRectFilled(ImVec2(static_cast<float>(cols.begin), static_cast<float>(rows.begin)),
                     ImVec2(static_cast<float>(cols.end), static_cast<float>(rows.end)), colour(c));
}

// Sky above the horizon; below it ground in bands between depression angles
// that double (0.5, 1, 2, ... 64 deg), alternately lighter and darker, so the
// ground streams past faster near the bottom of the picture, as a real
// out-front view does. Each pixel is filled once: a software rasteriser
// (Mesa's llvmpipe) pays for every layer.
void draw_scene(ImDrawList& list, const HudGeometry& g, const HudState& s, double horizon_row) {
  const double h = g.height_px;
  const Span all_cols{0.0, static_cast<double>(g.width_px)};
  double upper = pin(horizon_row, h);
  fill(list, all_cols, {0.0, upper}, palette::kSky);
  const double deg = 3.14159265358979323846 / 180.0;
  bool near = true;
  for (double d = 0.5; upper < h; d *= 2.0, near = !near) {
    const double lower = d > 90.0 ? h : pin(g.row_of_pitch(-d * deg, s.theta_D_rad), h);
    fill(list, all_cols, {upper, lower}, near ? palette::kGroundNear : palette::kGroundFar);
    upper = lower;
  }
}

void centred_text(ImDrawList& list, ImFont* font, float size_px, double cx, double cy, Rgb c, const char* text) {
  ImFont* f = font ? font : ImGui::GetFont();
  const ImVec2 extent = f->CalcTextSizeA(size_px, 1e9f, 0.0f, text);
  list.AddText(f, size_px, ImVec2(static_cast<float>(cx) - 0.5f * extent.x, static_cast<float>(cy) - 0.5f * extent.y),
               colour(c), text);
}

}  // namespace

void draw_hud(ImDrawList& list, const HudGeometry& g, const HudState& s, const HudFonts& fonts, bool synthetic_scene) {
  const HudLayout L = layout_hud(g, s);
  const double h = g.height_px, t = L.bar_thickness_px;
  if (synthetic_scene) {
    draw_scene(list, g, s, L.horizon_row);
    fill(list, {0.0, static_cast<double>(g.width_px)}, L.rows_of(pin(L.horizon_row, h)), palette::kHorizon);
  }

  const Span desired_rows{pin(L.desired_rows.begin, h), pin(L.desired_rows.end, h)};
  const Span adequate_rows{pin(L.adequate_rows.begin, h), pin(L.adequate_rows.end, h)};
  const Rgb desired = s.inside_desired ? palette::kDesiredLit : palette::kDesiredDim;
  const Rgb adequate = s.inside_adequate ? palette::kAdequateLit : palette::kAdequateDim;
  for (const Span& cols : {L.desired_cols_left, L.desired_cols_right}) fill(list, cols, desired_rows, desired);
  for (const Span& cols : {L.adequate_cols_left, L.adequate_cols_right}) fill(list, cols, adequate_rows, adequate);

  const Span task_rows = L.rows_of(pin(L.task_row, h));
  fill(list, L.task_cols_left, task_rows, palette::kTaskBars);
  fill(list, L.task_cols_right, task_rows, palette::kTaskBars);

  if (s.show_predicted_bar) {
    const Span predicted_rows = L.rows_of(pin(L.predicted_row, h));
    fill(list, L.predicted_cols_left, predicted_rows, palette::kPredictedBar);
    fill(list, L.predicted_cols_right, predicted_rows, palette::kPredictedBar);
  }

  // The boresight last: the aircraft's own reference is never hidden.
  const double cx = g.centre_column();
  fill(list, L.boresight_cols, L.rows_of(L.boresight_row), palette::kBoresight);
  fill(list, {cx - 0.5 * t, cx + 0.5 * t}, L.boresight_tick_rows, palette::kBoresight);

  if (s.link_lost) centred_text(list, fonts.large, fonts.large_px, cx, 0.15 * h, palette::kLinkLost, "LINK LOST");
  if (!s.message.empty())
    centred_text(list, fonts.small, fonts.small_px, cx, 0.92 * h, palette::kMessage, s.message.c_str());
}

}  // namespace reckon::station
