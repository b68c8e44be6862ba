// station/hud_geometry.h and hud_state.h: pitch to pixel rows in closed
// form (37 deg over the window height, thesis 4.3), the layout of every
// symbol, and the live score against the 5 / 10 mil bands (thesis 5.1.2).
#include "station/hud_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"

namespace reckon::station {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(HudGeometry, PixelsPerDegreeAreTheWindowHeightOver37Degrees) {
  // The thesis's digitised video: 480 lines, "roughly 13 video pixels per degree".
  const HudGeometry ntsc{640, 480};
  EXPECT_NEAR(ntsc.pixels_per_deg(), 480.0 / 37.0, 1e-12);
  EXPECT_NEAR(ntsc.pixels_per_deg(), 13.0, 0.03);
  const HudGeometry big{1024, 768};
  EXPECT_NEAR(big.pixels_per_deg(), 20.756757, 1e-6);
  EXPECT_NEAR(big.pixels_per_rad(), 768.0 / (37.0 * kDeg), 1e-9);
}

TEST(HudGeometry, RowOfPitchRelativeToTheBoresight) {
  const HudGeometry g{1024, 768};
  // The boresight (theta_D) is the centre row for any theta_D.
  for (double thD : {-20.0, -3.0, 0.0, 7.5, 45.0}) EXPECT_DOUBLE_EQ(g.row_of_pitch(thD * kDeg, thD * kDeg), 384.0);
  // 2 deg above the boresight: 384 - 2 * 768/37 = 342.486486...
  EXPECT_NEAR(g.row_of_pitch(5.0 * kDeg, 3.0 * kDeg), 342.486486, 1e-6);
  // Half the field of view above / below the boresight: the top / bottom edge.
  EXPECT_NEAR(g.row_of_pitch(21.5 * kDeg, 3.0 * kDeg), 0.0, 1e-9);
  EXPECT_NEAR(g.row_of_pitch(-15.5 * kDeg, 3.0 * kDeg), 768.0, 1e-9);
  // The horizon moves down as the nose comes up: theta_D = 4 deg puts it
  // 4 * 20.7568 = 83.027 rows below the centre.
  EXPECT_NEAR(g.row_of_pitch(0.0, 4.0 * kDeg), 467.027027, 1e-6);
  // pitch_of_row inverts row_of_pitch.
  for (double row : {0.0, 100.25, 384.0, 767.5}) EXPECT_NEAR(g.row_of_pitch(g.pitch_of_row(row, 0.1), 0.1), row, 1e-9);
}

TEST(HudGeometry, RefusesWindowsAndFieldsOfViewThatCannotBeDrawn) {
  EXPECT_THROW((HudGeometry{1024, 8}).validate(), InputError);
  EXPECT_THROW((HudGeometry{0, 768}).validate(), InputError);
  try {
    HudGeometry{1024, 768, 0.0}.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "vertical_fov_rad");
  }
}

HudState state(double thD_deg, double thT_deg, double pred_deg) {
  HudState s;
  s.theta_D_rad = thD_deg * kDeg;
  s.theta_T_rad = thT_deg * kDeg;
  s.theta_pred_display_rad = pred_deg * kDeg;
  return s;
}

TEST(HudLayout, SymbolsSitAtTheirPitchAngles) {
  const HudGeometry g{1024, 768};
  const HudLayout L = layout_hud(g, state(2.0, 6.0, 3.0));
  EXPECT_DOUBLE_EQ(L.boresight_row, 384.0);
  EXPECT_NEAR(L.task_row, 384.0 - 4.0 * 768.0 / 37.0, 1e-9);       // theta_T 4 deg above the boresight
  EXPECT_NEAR(L.predicted_row, 384.0 - 1.0 * 768.0 / 37.0, 1e-9);  // theta_pred_display 1 deg above
  EXPECT_NEAR(L.horizon_row, 384.0 + 2.0 * 768.0 / 37.0, 1e-9);
  // The bands: +/- 5 and 10 mil about theta_T; 0.005 rad * 1189.2745 px/rad = 5.946373 px.
  EXPECT_NEAR(L.desired_rows.length(), 2.0 * 5.946373, 1e-5);
  EXPECT_NEAR(L.adequate_rows.length(), 2.0 * 11.892746, 1e-5);
  EXPECT_NEAR(L.desired_rows.centre(), L.task_row, 1e-9);
  EXPECT_NEAR(L.adequate_rows.centre(), L.task_row, 1e-9);
  // Each symbol's columns are its own (halves mirrored about the centre).
  EXPECT_LT(L.boresight_cols.end, L.predicted_cols_right.begin);
  EXPECT_LT(L.predicted_cols_right.end, L.task_cols_right.begin);
  EXPECT_LE(L.task_cols_right.end, L.desired_cols_right.begin);
  EXPECT_LE(L.desired_cols_right.end, L.adequate_cols_right.begin);
  EXPECT_LE(L.adequate_cols_right.end, 1024.0);
  EXPECT_NEAR(512.0 - L.task_cols_left.end, L.task_cols_right.begin - 512.0, 1e-9);
  EXPECT_EQ(L.bar_thickness_px, 3.0);
}

TEST(HudLayout, PredictedBarOnTheBoresightWhenThePredictionIsWashedOut) {
  // Eq. 4.14 with theta_B = theta_D: theta_pred_display - theta_D is the
  // washout's output, 0 in steady state, so the bar sits on the boresight.
  const HudLayout L = layout_hud({800, 600}, state(-5.0, -1.0, -5.0));
  EXPECT_DOUBLE_EQ(L.predicted_row, L.boresight_row);
  EXPECT_DOUBLE_EQ(L.boresight_row, 300.0);
}

TEST(HudState, ValidateNamesTheField) {
  HudState s = state(1, 2, 3);
  s.theta_T_rad = std::numeric_limits<double>::quiet_NaN();
  try {
    s.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "theta_T_rad");
  }
  s = state(1, 2, 3);
  s.bands.adequate_rad = 0.004;
  try {
    s.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bands.adequate_rad");
  }
  s = state(1, 2, 3);
  s.inside_desired = true;
  EXPECT_THROW(s.validate(), InputError);
  s.inside_adequate = true;
  EXPECT_NO_THROW(s.validate());
}

TEST(TrackingScore, FiveAndTenMilBands) {
  const TaskBands b;  // 5 and 10 mil, thesis 5.1.2
  EXPECT_EQ(score_tracking_error(0.0, b), TrackingScore::desired);
  EXPECT_EQ(score_tracking_error(-0.005, b), TrackingScore::desired);
  EXPECT_EQ(score_tracking_error(0.0051, b), TrackingScore::adequate);
  EXPECT_EQ(score_tracking_error(-0.010, b), TrackingScore::adequate);
  EXPECT_EQ(score_tracking_error(0.0101, b), TrackingScore::outside);
  // 0.3 deg = 5.24 mil: just outside desired.
  EXPECT_EQ(score_tracking_error(0.3 * kDeg, b), TrackingScore::adequate);
  EXPECT_THROW(score_tracking_error(std::numeric_limits<double>::infinity(), b), InputError);
}

}  // namespace
}  // namespace reckon::station
