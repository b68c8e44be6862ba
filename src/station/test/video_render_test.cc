// HudRenderer::draw with a video frame (Appendix C.4.1): the camera picture
// is the out-front background in place of the synthetic scene, scaled to the
// window's height with its aspect kept, and the symbology is drawn on top of
// it at the same rows as over the scene.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "station/hud_palette.h"
#include "station/hud_renderer.h"

namespace reckon::station {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr int kW = 1024, kH = 768;
constexpr Rgb kVideo{90, 60, 200};  // a colour the palette does not use

RgbImage solid(int w, int h, Rgb c) {
  RgbImage im;
  im.width = w;
  im.height = h;
  im.rgb.resize(3 * static_cast<std::size_t>(w * h));
  for (std::size_t i = 0; i < im.rgb.size(); i += 3) {
    im.rgb[i] = c.r;
    im.rgb[i + 1] = c.g;
    im.rgb[i + 2] = c.b;
  }
  return im;
}

int count(const RgbImage& im, Rgb c) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += im.at(x, y) == c;
  return n;
}

// The rows of column x with colour c: centre of the run (pixel centres).
double centre_of_run(const RgbImage& im, int x, Rgb c) {
  int first = -1, last = -1;
  for (int y = 0; y < im.height; ++y)
    if (im.at(x, y) == c) {
      if (first < 0) first = y;
      last = y;
    }
  return first < 0 ? -1.0 : 0.5 * (first + last) + 0.5;
}

class VideoRender : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* require = std::getenv("RECKON_REQUIRE_DISPLAY");
    try {
      hud_ = std::make_unique<HudRenderer>(HudWindowOptions{kW, kH});
    } catch (const DisplayUnavailable& e) {
      if (require && std::string(require) == "1") FAIL() << "RECKON_REQUIRE_DISPLAY=1 but " << e.what();
      GTEST_SKIP() << "no display for the HUD rendering test (" << e.what() << "); run it under Xvfb";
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

double expected_row(double angle_deg, double theta_D_deg) { return kH / 2.0 - (angle_deg - theta_D_deg) * kH / 37.0; }

TEST_F(VideoRender, VideoFrameIsTheBackgroundAndTheSymbologyStaysOnTop) {
  const HudState s = state(2.0, 5.0, 3.5);
  const RgbImage video = solid(320, 240, kVideo);  // 4:3, as the window
  hud_->draw(s, &video);
  const RgbImage im = hud_->read_frame();
  // The picture everywhere no symbol is: the corners, and the column at the
  // window's edge except the message-free rows.
  for (const auto& [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}, {4, kH / 2}})
    EXPECT_EQ(im.at(x, y), kVideo) << x << "," << y;
  EXPECT_GT(count(im, kVideo), kW * kH * 9 / 10);
  // No synthetic scene or horizon line under a camera picture.
  EXPECT_EQ(count(im, palette::kSky), 0);
  EXPECT_EQ(count(im, palette::kGroundNear) + count(im, palette::kGroundFar), 0);
  EXPECT_EQ(count(im, palette::kHorizon), 0);
  // The symbology over it, within a pixel of the closed form.
  EXPECT_NEAR(centre_of_run(im, kW / 2 - 20, palette::kBoresight), kH / 2.0, 1.0);
  EXPECT_NEAR(centre_of_run(im, kW / 2 - 266, palette::kTaskBars), expected_row(5.0, 2.0), 1.0);
  EXPECT_NEAR(centre_of_run(im, kW / 2 + 266, palette::kTaskBars), expected_row(5.0, 2.0), 1.0);
  EXPECT_NEAR(centre_of_run(im, kW / 2 - 100, palette::kPredictedBar), expected_row(3.5, 2.0), 1.0);
  EXPECT_GT(count(im, palette::kDesiredDim), 100);

  // Without a frame the synthetic scene is back.
  hud_->draw(s);
  const RgbImage scene = hud_->read_frame();
  EXPECT_EQ(count(scene, kVideo), 0);
  EXPECT_GT(count(scene, palette::kSky), 1000);
}

TEST_F(VideoRender, ASquareFrameFillsTheHeightCentredWithItsAspectKept) {
  // 240x240 over 768 rows is 768 columns wide, from column 128 to 896.
  const RgbImage video = solid(240, 240, kVideo);
  hud_->draw(state(0.0, 0.0, 0.0), &video);
  const RgbImage im = hud_->read_frame();
  const int y = kH - 10;
  EXPECT_EQ(im.at(127, y), (Rgb{0, 0, 0}));
  EXPECT_EQ(im.at(128, y), kVideo);
  EXPECT_EQ(im.at(895, y), kVideo);
  EXPECT_EQ(im.at(896, y), (Rgb{0, 0, 0}));
  // A new frame of the same size replaces the picture (the sub-image upload).
  const RgbImage next = solid(240, 240, Rgb{10, 200, 30});
  hud_->draw(state(0.0, 0.0, 0.0), &next);
  EXPECT_EQ(hud_->read_frame().at(500, y), (Rgb{10, 200, 30}));
}

}  // namespace
}  // namespace reckon::station
