#include "station/hud_geometry.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::station {

void HudGeometry::validate() const {
  const auto size = [](const char* field, int v) {
    if (v < 16 || v > 16384) throw InputError(field, std::to_string(v), "must be from 16 to 16384 pixels");
  };
  size("width_px", width_px);
  size("height_px", height_px);
  if (!std::isfinite(vertical_fov_rad) || !(vertical_fov_rad > 0.0) || !(vertical_fov_rad < 3.14159265358979323846))
    throw InputError("vertical_fov_rad", format_number(vertical_fov_rad), "must be between 0 and pi");
}

double HudGeometry::pixels_per_deg() const { return pixels_per_rad() * 3.14159265358979323846 / 180.0; }

HudLayout layout_hud(const HudGeometry& g, const HudState& s) {
  g.validate();
  s.validate();
  HudLayout L;
  // 3 px at up to 800 rows, thicker on big windows so a bar stays visible.
  L.bar_thickness_px = std::max(3.0, std::round(g.height_px / 256.0));
  const double cx = g.centre_column(), w = g.width_px;
  const auto mirror = [cx, w](double inner, double outer, Span& left, Span& right) {
    left = {cx - outer * w, cx - inner * w};
    right = {cx + inner * w, cx + outer * w};
  };

  L.horizon_row = g.row_of_pitch(0.0, s.theta_D_rad);
  L.boresight_row = g.boresight_row();
  L.boresight_cols = {cx - 0.04 * w, cx + 0.04 * w};
  L.boresight_tick_rows = {L.boresight_row - 0.03 * g.height_px, L.boresight_row + 0.03 * g.height_px};

  L.predicted_row = g.row_of_pitch(s.theta_pred_display_rad, s.theta_D_rad);
  mirror(0.06, 0.15, L.predicted_cols_left, L.predicted_cols_right);

  L.task_row = g.row_of_pitch(s.theta_T_rad, s.theta_D_rad);
  mirror(0.19, 0.33, L.task_cols_left, L.task_cols_right);

  // Pitch up is up the screen: theta_T + band is the upper (smaller) row.
  const double ppr = g.pixels_per_rad();
  L.desired_rows = {L.task_row - s.bands.desired_rad * ppr, L.task_row + s.bands.desired_rad * ppr};
  L.adequate_rows = {L.task_row - s.bands.adequate_rad * ppr, L.task_row + s.bands.adequate_rad * ppr};
  mirror(0.335, 0.345, L.desired_cols_left, L.desired_cols_right);
  mirror(0.345, 0.355, L.adequate_cols_left, L.adequate_cols_right);
  return L;
}

}  // namespace reckon::station
