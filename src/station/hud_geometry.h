#pragma once
// Where the HUD puts things: pitch angles to pixel rows, and the place of
// every symbol in a window. Pure functions of the window size and the
// HudState, so the renderer draws exactly this and the tests check it.
//
// The out-front view is the camera's (thesis 4.3): fixed to the aircraft, 37
// deg of vertical field of view over the full window height, with a constant
// pixels per degree (the thesis's "roughly 13 video pixels per degree" is 480
// digitised lines over 37 deg). The boresight, the camera axis, sits at the
// centre of the window and points at the delayed pitch theta_D. A symbol at
// world pitch p (from the horizon) is therefore drawn
//
//   row(p) = H/2 - (p - theta_D) * H / fov            rows grow downwards
//
// so the horizon (p = 0) moves down as theta_D grows, the task bars sit at
// row(theta_T) (on the boresight when theta_T = theta_D: zero tracking error,
// eq. F.1), and the predicted bar at row(theta_pred_display): with eq. 4.14's
// boresight reference theta_B = theta_D its offset from the boresight is the
// (washed-out) prediction theta_pred - theta_D of eq. 4.15.
//
// Coordinates are continuous pixel coordinates with (0, 0) the top-left
// corner of the top-left pixel; pixel row i covers [i, i+1). A linear map
// rather than a pinhole's tan(): the thesis scaled the video by pixels per
// degree, and tan differs from it by 3.6 % at the window's edge (18.5 deg).
#include "station/hud_state.h"

namespace reckon::station {

inline constexpr double kThesisVerticalFov_deg = 37.0;  // thesis 4.3
inline constexpr double kThesisVerticalFov_rad = kThesisVerticalFov_deg * 3.14159265358979323846 / 180.0;

struct HudGeometry {
  int width_px = 1024;
  int height_px = 768;
  double vertical_fov_rad = kThesisVerticalFov_rad;

  // InputError naming the field unless the sizes are in 16..16384 px and the
  // field of view in (0, 180) deg.
  void validate() const;
  double pixels_per_rad() const { return height_px / vertical_fov_rad; }
  double pixels_per_deg() const;
  double boresight_row() const { return 0.5 * height_px; }
  double centre_column() const { return 0.5 * width_px; }
  // The row of world pitch p when the boresight points at theta_D.
  double row_of_pitch(double pitch_rad, double theta_D_rad) const {
    return boresight_row() - (pitch_rad - theta_D_rad) * pixels_per_rad();
  }
  // The inverse: the world pitch seen at a row.
  double pitch_of_row(double row, double theta_D_rad) const {
    return theta_D_rad + (boresight_row() - row) / pixels_per_rad();
  }
};

// A half-open interval [begin, end) of pixel coordinates.
struct Span {
  double begin = 0.0, end = 0.0;
  double centre() const { return 0.5 * (begin + end); }
  double length() const { return end - begin; }
};

// Every symbol as axis-aligned rectangles. Bars come in a left and a right
// half, mirrored about the centre column; the boresight is one cross at the
// centre. The halves of different symbols never share columns, so each can
// be seen even when all sit on the same row.
struct HudLayout {
  double bar_thickness_px = 3.0;  // of every bar and line

  double horizon_row = 0.0;  // row(0)
  Span boresight_cols;       // the horizontal arm, at boresight_row
  double boresight_row = 0.0;
  Span boresight_tick_rows;  // the vertical tick, centred on the centre column

  double task_row = 0.0;  // row(theta_T)
  Span task_cols_left, task_cols_right;

  double predicted_row = 0.0;  // row(theta_pred_display)
  Span predicted_cols_left, predicted_cols_right;

  // The bands about theta_T, drawn as brackets outboard of the task bars.
  Span desired_rows, adequate_rows;
  Span desired_cols_left, desired_cols_right;
  Span adequate_cols_left, adequate_cols_right;

  Span rows_of(double row) const { return {row - 0.5 * bar_thickness_px, row + 0.5 * bar_thickness_px}; }
};

// The layout of a (validated) state in a (validated) window. InputError from
// either validate().
HudLayout layout_hud(const HudGeometry& geometry, const HudState& state);

}  // namespace reckon::station
