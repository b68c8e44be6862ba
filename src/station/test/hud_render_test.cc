// station/hud_renderer.h under a real X display and OpenGL (Xvfb and Mesa's
// llvmpipe in CI): frames are drawn offscreen, read back, and each symbol is
// found by its colour (hud_palette.h). Its rows must be where the closed
// form puts them, H/2 - (angle - theta_D) * H / 37 deg, within a pixel.
#include "station/hud_renderer.h"

#include <stb_image.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "station/hud_palette.h"

namespace reckon::station {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr int kW = 1024, kH = 768;

// The closed form, written here apart from hud_geometry.cc.
double expected_row(double angle_deg, double theta_D_deg) { return kH / 2.0 - (angle_deg - theta_D_deg) * kH / 37.0; }

// The rows (as pixel centres, i + 0.5) where column x has colour c.
std::vector<double> rows_with(const RgbImage& im, int x, Rgb c) {
  std::vector<double> rows;
  for (int y = 0; y < im.height; ++y)
    if (im.at(x, y) == c) rows.push_back(y + 0.5);
  return rows;
}

// The centre of the one contiguous run of colour c in column x; NaN if there
// is none or it is broken.
double centre_of_run(const RgbImage& im, int x, Rgb c) {
  const auto rows = rows_with(im, x, c);
  if (rows.empty() || rows.back() - rows.front() != static_cast<double>(rows.size() - 1)) return std::nan("");
  return 0.5 * (rows.front() + rows.back());
}

int count(const RgbImage& im, Rgb c, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < im.width; ++x) n += im.at(x, y) == c;
  return n;
}

class HudRender : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* require = std::getenv("RECKON_REQUIRE_DISPLAY");
    const bool required = require && std::string(require) == "1";
    try {
      hud_ = std::make_unique<HudRenderer>(HudWindowOptions{kW, kH});
    } catch (const DisplayUnavailable& e) {
      if (required) FAIL() << "RECKON_REQUIRE_DISPLAY=1 but " << e.what();
      GTEST_SKIP() << "no display for the HUD rendering test (" << e.what()
                   << "); run it under Xvfb, as .ci/run does";
    }
    // Without X, SDL may fall back to its EGL "offscreen" driver and still
    // draw; CI gives an X server (Xvfb) and checks that it is the one used.
    if (required && std::getenv("DISPLAY")) {
      ASSERT_EQ(hud_->video_driver(), "x11");
    }
  }
  std::unique_ptr<HudRenderer> hud_;
};

HudState state(double thD_deg, double thT_deg, double pred_deg) {
  HudState s;
  s.theta_D_rad = thD_deg * kDeg;
  s.theta_T_rad = thT_deg * kDeg;
  s.theta_pred_display_rad = pred_deg * kDeg;
  return s;
}

TEST_F(HudRender, SymbolsAreWhereTheStatePutsThemWithinAPixel) {
  std::printf("SDL video driver %s, GL renderer %s\n", hud_->video_driver().c_str(), hud_->gl_renderer().c_str());
  struct Case {
    double thD, thT, pred;
  };
  // Nose above the task and the prediction leading up; on the task with the
  // prediction below; nose high above the horizon; an odd sub-pixel offset.
  for (const Case c : {Case{2.0, 5.0, 3.5}, Case{-4.0, -4.0, -6.0}, Case{10.0, 1.0, 12.0}, Case{0.37, -2.71, 1.13}}) {
    SCOPED_TRACE("theta_D " + std::to_string(c.thD) + " theta_T " + std::to_string(c.thT) + " pred " + std::to_string(c.pred));
    hud_->draw(state(c.thD, c.thT, c.pred));
    const RgbImage im = hud_->read_frame();
    ASSERT_EQ(im.width, kW);
    ASSERT_EQ(im.height, kH);
    // Boresight: its arm just left of the vertical tick; always the centre row.
    EXPECT_NEAR(centre_of_run(im, kW / 2 - 20, palette::kBoresight), kH / 2.0, 1.0);
    // Task bars, both halves (columns 0.19..0.33 W from the centre).
    EXPECT_NEAR(centre_of_run(im, kW / 2 - 266, palette::kTaskBars), expected_row(c.thT, c.thD), 1.0);
    EXPECT_NEAR(centre_of_run(im, kW / 2 + 266, palette::kTaskBars), expected_row(c.thT, c.thD), 1.0);
    // Predicted bar (0.06..0.15 W).
    EXPECT_NEAR(centre_of_run(im, kW / 2 - 100, palette::kPredictedBar), expected_row(c.pred, c.thD), 1.0);
    EXPECT_NEAR(centre_of_run(im, kW / 2 + 100, palette::kPredictedBar), expected_row(c.pred, c.thD), 1.0);
    // Horizon at the window's edge, where no symbol is.
    EXPECT_NEAR(centre_of_run(im, 4, palette::kHorizon), expected_row(0.0, c.thD), 1.0);
    // Bands about theta_T: 5 mil = 5.95 px and 10 mil = 11.89 px each side.
    const double ppr = kH / (37.0 * kDeg);
    const auto desired = rows_with(im, kW / 2 + 348, palette::kDesiredDim);
    ASSERT_FALSE(desired.empty());
    EXPECT_NEAR(desired.front() - 0.5, expected_row(c.thT, c.thD) - 0.005 * ppr, 1.0);
    EXPECT_NEAR(desired.back() + 0.5, expected_row(c.thT, c.thD) + 0.005 * ppr, 1.0);
    const auto adequate = rows_with(im, kW / 2 - 358, palette::kAdequateDim);
    ASSERT_FALSE(adequate.empty());
    EXPECT_NEAR(adequate.front() - 0.5, expected_row(c.thT, c.thD) - 0.010 * ppr, 1.0);
    EXPECT_NEAR(adequate.back() + 0.5, expected_row(c.thT, c.thD) + 0.010 * ppr, 1.0);
    // Sky above the horizon, ground below (on the edge column).
    const int hz = static_cast<int>(expected_row(0.0, c.thD));
    if (hz - 5 >= 0) {
      EXPECT_EQ(im.at(4, hz - 5), palette::kSky);
    }
    if (hz + 5 < kH) {
      EXPECT_NE(im.at(4, hz + 5), palette::kSky);
    }
  }
  EXPECT_EQ(hud_->frames_drawn(), 4);
}

TEST_F(HudRender, BandsLightWhileThePilotIsInsideThem) {
  HudState s = state(1.0, 1.2, 1.0);
  s.inside_desired = s.inside_adequate = true;
  hud_->draw(s);
  RgbImage im = hud_->read_frame();
  EXPECT_GT(count(im, palette::kDesiredLit, 0, kH), 100);
  EXPECT_GT(count(im, palette::kAdequateLit, 0, kH), 100);
  EXPECT_EQ(count(im, palette::kDesiredDim, 0, kH), 0);
  s.inside_desired = false;
  hud_->draw(s);
  im = hud_->read_frame();
  EXPECT_EQ(count(im, palette::kDesiredLit, 0, kH), 0);
  EXPECT_GT(count(im, palette::kDesiredDim, 0, kH), 100);
  EXPECT_GT(count(im, palette::kAdequateLit, 0, kH), 100);
}

TEST_F(HudRender, LinkLostIsWrittenAcrossTheTopAndTheBarCanBeHidden) {
  HudState s = state(0.0, 3.0, 1.0);
  hud_->draw(s);
  RgbImage im = hud_->read_frame();
  EXPECT_EQ(count(im, palette::kLinkLost, 0, kH), 0);
  EXPECT_GT(count(im, palette::kPredictedBar, 0, kH), 0);
  s.link_lost = true;
  s.show_predicted_bar = false;
  s.message = "trim shot";
  hud_->draw(s);
  im = hud_->read_frame();
  // The glyphs' cores are pure red, in the top quarter only.
  EXPECT_GT(count(im, palette::kLinkLost, 0, kH / 4), 1000);
  EXPECT_EQ(count(im, palette::kLinkLost, kH / 4, kH), 0);
  EXPECT_EQ(count(im, palette::kPredictedBar, 0, kH), 0);
  EXPECT_GT(count(im, palette::kMessage, kH * 3 / 4, kH), 50);
  hud_->screenshot(std::string(RECKON_STATION_SCREENSHOT_DIR) + "/hud_link_lost.png");
}

TEST_F(HudRender, ScreenshotIsThePngOfTheLastFrame) {
  EXPECT_THROW(hud_->screenshot(::testing::TempDir() + "/none.png"), InputError);  // nothing drawn yet
  HudState s = state(3.0, 5.0, 4.2);
  s.inside_adequate = true;
  s.message = "task 1A  pass 2";
  hud_->draw(s);
  const std::string path = std::string(RECKON_STATION_SCREENSHOT_DIR) + "/hud_screenshot.png";
  hud_->screenshot(path);
  int w = 0, h = 0, n = 0;
  unsigned char* png = stbi_load(path.c_str(), &w, &h, &n, 3);
  ASSERT_NE(png, nullptr) << path;
  const RgbImage im = hud_->read_frame();
  ASSERT_EQ(w, kW);
  ASSERT_EQ(h, kH);
  EXPECT_TRUE(std::equal(im.rgb.begin(), im.rgb.end(), png));  // lossless, same orientation
  stbi_image_free(png);
  EXPECT_THROW(hud_->screenshot("/nonexistent-folder/hud.png"), InputError);
}

TEST_F(HudRender, AVisibleWindowDrawsTheSameFrameAsAHiddenOne) {
  HudWindowOptions shown{kW, kH};
  shown.visible = true;
  shown.title = "reckon station test";
  HudRenderer visible(shown);  // a second window and GL context beside the fixture's
  const HudState s = state(-1.5, 2.25, 0.5);
  visible.draw(s);
  EXPECT_TRUE(visible.poll_events());  // nobody closed it
  hud_->draw(s);
  const RgbImage a = visible.read_frame(), b = hud_->read_frame();
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_NEAR(centre_of_run(a, kW / 2 + 266, palette::kTaskBars), expected_row(2.25, -1.5), 1.0);
}

TEST_F(HudRender, RefusesAStateWithANonFiniteAngle) {
  HudState s = state(0, 0, 0);
  s.theta_pred_display_rad = std::nan("");
  EXPECT_THROW(hud_->draw(s), InputError);
  EXPECT_EQ(hud_->frames_drawn(), 0);
}

}  // namespace
}  // namespace reckon::station
