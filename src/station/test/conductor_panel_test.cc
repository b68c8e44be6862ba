// station/conductor_panel.h and event_pump.h under a real X display (Xvfb
// and Mesa's llvmpipe in CI): the panel renders offscreen, shown or hidden;
// red appears on it exactly when something is wrong; the HUD and the panel
// draw alternately in one thread and the HUD's pixels are those of a HUD
// drawn alone; SDL's events reach the right window and come back as
// commands.
#include "station/conductor_panel.h"

#include <SDL.h>
#include <stb_image.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "station/card_draw.h"
#include "station/event_pump.h"
#include "station/hud_renderer.h"
#include "station/rating_conversation.h"

namespace reckon::station {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Red-dominant pixels: the alarm colour's glyph cores and their
// anti-aliased edges over the dark background. Nothing else on the panel is red.
int red_pixels(const RgbImage& im, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < im.width; ++x) {
      const Rgb c = im.at(x, y);
      n += c.r >= 150 && c.g <= 90 && c.b <= 90;
    }
  return n;
}

ConductorView healthy_view() {
  ConductorView v;
  v.configuration = {"neal-smith-2D", "127.0.0.1:14591", "lead-lag:0.1", "1A", 0.1, 30.0, ""};
  v.pass = {3, "TP 4", 12.34, 60.0, PassPhase::running};
  v.link.state = link::LinkState::alive;
  v.link.latency_s = 0.0852;
  v.link.clock_offset_s = -0.0031;
  v.link.round_trip_s = 0.1704;
  v.link.horizon_s = 0.1852;
  v.link.packets_received = 12345;
  v.timing.frames = 1800;
  v.timing.estimator_predictor = {1.234, 1.1, 4.0};
  v.timing.render = {8123.4, 8000.0, 12000.6};
  v.stick = {"joystick", "Thrustmaster T.16000M", "joystick 0: Thrustmaster T.16000M (calibrated)", 0.1234, -0.01};
  v.recorder = {"/data/session-7.db", 1200, 30, 0, true, ""};
  v.score.rmste_deg = 0.4123;
  v.score.desired_percent = 62.5;
  v.score.adequate_percent = 88.04;
  return v;
}

// Without any display the tests skip, unless RECKON_REQUIRE_DISPLAY=1 (CI).
template <class Window, class Options>
std::unique_ptr<Window> open_or_skip(const Options& options, std::string* skip) {
  const char* require = std::getenv("RECKON_REQUIRE_DISPLAY");
  const bool required = require && std::string(require) == "1";
  try {
    return std::make_unique<Window>(options);
  } catch (const DisplayUnavailable& e) {
    if (required) ADD_FAILURE() << "RECKON_REQUIRE_DISPLAY=1 but " << e.what();
    *skip = e.what();
    return nullptr;
  }
}

class ConductorPanelRender : public ::testing::Test {
 protected:
  void SetUp() override {
    ConductorPanelOptions o;
    o.visible = false;
    std::string why;
    panel_ = open_or_skip<ConductorPanel>(o, &why);
    if (!panel_) GTEST_SKIP() << "no display for the conductor panel test (" << why << ")";
  }
  std::unique_ptr<ConductorPanel> panel_;
};

TEST_F(ConductorPanelRender, RendersOffscreenAndGoesRedOnlyWhenSomethingIsWrong) {
  EXPECT_THROW(panel_->read_frame(), InputError);  // nothing drawn yet
  const auto t0 = std::chrono::steady_clock::now();
  panel_->draw(healthy_view());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("conductor panel frame (first, 1000x640): %.1f ms\n", ms);
  RgbImage healthy = panel_->read_frame();
  ASSERT_EQ(healthy.width, 1000);
  ASSERT_EQ(healthy.height, 640);
  EXPECT_EQ(healthy.at(healthy.width - 2, healthy.height - 2), conductor_palette::kBackground);
  EXPECT_EQ(red_pixels(healthy, 0, healthy.height), 0);
  // White value text and blue titles are there.
  int titles = 0, text = 0;
  for (int y = 0; y < healthy.height; ++y)
    for (int x = 0; x < healthy.width; ++x) {
      titles += healthy.at(x, y) == conductor_palette::kTitle;
      text += healthy.at(x, y) == conductor_palette::kNormal;
    }
  EXPECT_GT(titles, 200);
  EXPECT_GT(text, 1000);

  ConductorView lost = healthy_view();
  lost.link.state = link::LinkState::lost;
  panel_->draw(lost);
  EXPECT_EQ(panel_->last_text().sections[2].rows[0].value, "LINK LOST");
  const RgbImage red = panel_->read_frame();
  // One red row below the warning line: in the left column (the Link section).
  EXPECT_GT(red_pixels(red, 0, red.height), 60);
  int right = 0;
  for (int y = 0; y < red.height; ++y)
    for (int x = red.width / 2; x < red.width; ++x) {
      const Rgb c = red.at(x, y);
      right += c.r >= 150 && c.g <= 90 && c.b <= 90;
    }
  EXPECT_EQ(right, 0);

  // Steady state, for docs/station.md: the median of 10 frames.
  std::vector<double> frame_ms;
  for (int i = 0; i < 10; ++i) {
    const auto t = std::chrono::steady_clock::now();
    panel_->draw(lost);
    frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
  }
  std::sort(frame_ms.begin(), frame_ms.end());
  std::printf("conductor panel frame (median of 10): %.1f ms\n", 0.5 * (frame_ms[4] + frame_ms[5]));

  // A warning line is red across the top, above everything else.
  ConductorView warned = healthy_view();
  warned.warnings = {"no telemetry from 127.0.0.1:14591 for 5 s"};
  panel_->draw(warned);
  const RgbImage top = panel_->read_frame();
  EXPECT_GT(red_pixels(top, 0, 40), 150);
  EXPECT_EQ(red_pixels(top, 40, top.height), 0);
  EXPECT_EQ(panel_->frames_drawn(), 13);
}

TEST_F(ConductorPanelRender, ScreenshotOfAPassInTrouble) {
  ConductorView v = healthy_view();
  v.link.state = link::LinkState::lost;
  v.link.time_lost_s = 1.2;
  v.link.losses = 2;
  v.link.garbage_dropped = 3;
  v.timing.missed_frames = 2;
  v.warnings = {"stick unplugged: keyboard fallback", "no telemetry from 127.0.0.1:14591 for 0.4 s"};
  v.stick = {"keyboard", "", "stick 0 unplugged; keyboard (Up/Down arrows)", 0.0, -0.01};
  panel_->draw(v);
  const std::string path = std::string(RECKON_STATION_SCREENSHOT_DIR) + "/conductor_panel.png";
  panel_->screenshot(path);
  int w = 0, h = 0, n = 0;
  unsigned char* png = stbi_load(path.c_str(), &w, &h, &n, 3);
  ASSERT_NE(png, nullptr) << path;
  const RgbImage im = panel_->read_frame();
  ASSERT_EQ(w, im.width);
  ASSERT_EQ(h, im.height);
  EXPECT_TRUE(std::equal(im.rgb.begin(), im.rgb.end(), png));
  stbi_image_free(png);
  EXPECT_THROW(panel_->screenshot("/nonexistent-folder/panel.png"), InputError);
}

TEST_F(ConductorPanelRender, HiddenAndShownAtRunTimeDrawingTheSameFrame) {
  SDL_Window* w = SDL_GetWindowFromID(panel_->window_id());
  ASSERT_NE(w, nullptr);
  EXPECT_FALSE(panel_->visible());
  EXPECT_TRUE(SDL_GetWindowFlags(w) & SDL_WINDOW_HIDDEN);
  const ConductorView v = healthy_view();
  panel_->draw(v);
  const RgbImage hidden = panel_->read_frame();
  panel_->show();
  EXPECT_TRUE(panel_->visible());
  EXPECT_TRUE(SDL_GetWindowFlags(w) & SDL_WINDOW_SHOWN);
  panel_->draw(v);
  EXPECT_TRUE(panel_->read_frame().rgb == hidden.rgb);
  panel_->toggle();
  EXPECT_FALSE(panel_->visible());
  EXPECT_TRUE(SDL_GetWindowFlags(w) & SDL_WINDOW_HIDDEN);
  panel_->draw(v);  // a hidden panel still renders
  EXPECT_EQ(panel_->frames_drawn(), 3);
  EXPECT_TRUE(panel_->read_frame().rgb == hidden.rgb);
}

TEST_F(ConductorPanelRender, HudPixelsAreUntouchedByThePanelDrawnBetweenItsFrames) {
  HudState s;
  s.theta_D_rad = 2.0 * kDeg;
  s.theta_T_rad = 5.0 * kDeg;
  s.theta_pred_display_rad = 3.5 * kDeg;
  s.inside_adequate = true;
  s.link_lost = true;
  s.message = "pass 3";
  RgbImage alone;
  {
    // A HUD drawn with the panel's window idle (its contexts not current).
    HudRenderer hud(HudWindowOptions{1024, 768});
    hud.draw(s);
    alone = hud.read_frame();
  }
  HudRenderer hud(HudWindowOptions{1024, 768});
  ConductorView v = healthy_view();
  v.link.state = link::LinkState::lost;
  v.warnings = {"no telemetry for 5 s"};
  RgbImage panel_first;
  for (int frame = 0; frame < 4; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    hud.draw(s);
    v.timing.frames = frame;
    panel_->draw(v);
    const RgbImage panel_now = panel_->read_frame();
    EXPECT_TRUE(hud.read_frame().rgb == alone.rgb);  // read after the panel drew
    if (frame == 0) panel_first = panel_now;
    EXPECT_GT(red_pixels(panel_now, 0, panel_now.height), 60);
    EXPECT_EQ(panel_now.width, 1000);
  }
  // The panel's own frame does not depend on the HUD having drawn between:
  // the same view gives the same pixels.
  v.timing.frames = 0;
  panel_->draw(v);
  EXPECT_TRUE(panel_->read_frame().rgb == panel_first.rgb);
  EXPECT_EQ(hud.frames_drawn(), 4);
}

TEST_F(ConductorPanelRender, DrawIfDueDrawsAtTheRefreshRate) {
  // The fixture's panel: 5 Hz. A 30 Hz loop over 1 s draws it every 6th
  // frame, k = 0, 6, 12, 18, 24, 30 (0.6 s is 18/30 = 0.59999999999999998
  // in floating point, just short of 0.4 + 0.2: the slack takes it).
  int drawn = 0;
  for (int k = 0; k <= 30; ++k) drawn += panel_->draw_if_due(healthy_view(), k / 30.0);
  EXPECT_EQ(drawn, 6);
  EXPECT_EQ(panel_->frames_drawn(), 6);
  EXPECT_FALSE(panel_->draw_if_due(healthy_view(), 1.1));
  EXPECT_TRUE(panel_->draw_if_due(healthy_view(), 1.2));
}

TEST(ConductorPanelOptionsTest, BadOptionsNameTheField) {
  auto field_of = [](const ConductorPanelOptions& o) {
    try {
      o.validate();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  ConductorPanelOptions o;
  EXPECT_EQ(field_of(o), "none");
  o.width_px = 100;
  EXPECT_EQ(field_of(o), "conductor panel width_px");
  o = {};
  o.display = -1;
  EXPECT_EQ(field_of(o), "conductor panel display");
  o = {};
  o.x_px = 1920;
  EXPECT_EQ(field_of(o), "conductor panel y_px");
  o.y_px = 0;
  EXPECT_EQ(field_of(o), "none");
  o.font_px = 100.0f;
  EXPECT_EQ(field_of(o), "conductor panel font_px");
  o.font_px = 16.0f;
  o.refresh_hz = 0.0;
  EXPECT_EQ(field_of(o), "conductor panel refresh_hz");
}

TEST_F(ConductorPanelRender, AMonitorThatIsNotThereIsAnInputError) {
  ConductorPanelOptions o;
  o.visible = false;
  o.display = 99;
  try {
    ConductorPanel p(o);
    ADD_FAILURE() << "display 99 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "reckon conductor display");
    EXPECT_NE(std::string(e.what()).find("numbered from 0"), std::string::npos) << e.what();
  }
  // At a desktop position instead: where SDL was asked to put it.
  o.display = 0;
  o.x_px = 40;
  o.y_px = 30;
  ConductorPanel p(o);
  int x = -1, y = -1;
  SDL_GetWindowPosition(SDL_GetWindowFromID(p.window_id()), &x, &y);
  EXPECT_EQ(x, 40);
  EXPECT_EQ(y, 30);
}

TEST(ConductorKeys, TheConductorsKeysAndNoOthers) {
  EXPECT_EQ(command_for_key(SDLK_F1, KMOD_NONE), ConductorCommand::toggle_panel);
  EXPECT_EQ(command_for_key(SDLK_SPACE, KMOD_NONE), ConductorCommand::start_pause);
  EXPECT_EQ(command_for_key(SDLK_ESCAPE, KMOD_NONE), ConductorCommand::abort);
  EXPECT_EQ(command_for_key(SDLK_t, KMOD_LSHIFT), ConductorCommand::trim_shot);
  EXPECT_EQ(command_for_key(SDLK_t, KMOD_LCTRL), ConductorCommand::none);
  EXPECT_EQ(command_for_key(SDLK_UP, KMOD_NONE), ConductorCommand::none);  // the keyboard stick's
  EXPECT_EQ(command_for_key(SDLK_DOWN, KMOD_NONE), ConductorCommand::none);
  EXPECT_EQ(to_string(ConductorCommand::start_pause), "start/pause");
}

SDL_Event window_event(Uint32 id, SDL_WindowEventID what) {
  SDL_Event e{};
  e.type = SDL_WINDOWEVENT;
  e.window.windowID = id;
  e.window.event = static_cast<Uint8>(what);
  return e;
}

SDL_Event key(Uint32 id, SDL_Keycode sym, Uint8 repeat = 0, Uint16 mod = KMOD_NONE) {
  SDL_Event e{};
  e.type = SDL_KEYDOWN;
  e.key.windowID = id;
  e.key.state = SDL_PRESSED;
  e.key.repeat = repeat;
  e.key.keysym.sym = sym;
  e.key.keysym.scancode = SDL_GetScancodeFromKey(sym);
  e.key.keysym.mod = mod;
  return e;
}

void push(SDL_Event e) { ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError(); }

TEST_F(ConductorPanelRender, EventsGoToTheirWindowAndKeysComeBackAsCommands) {
  HudRenderer hud(HudWindowOptions{640, 480});
  panel_->show();
  EventPump pump(hud, panel_.get());
  pump.pump();  // the windows' own start-up events
  using C = ConductorCommand;

  // Closing the conductor's window hides it; the run goes on.
  push(window_event(panel_->window_id(), SDL_WINDOWEVENT_CLOSE));
  EXPECT_TRUE(pump.pump().empty());
  EXPECT_FALSE(panel_->visible());
  EXPECT_TRUE(hud.open());
  EXPECT_FALSE(pump.run_ended());

  // F1 typed in the pilot's window brings it back.
  push(key(hud.window_id(), SDLK_F1));
  EXPECT_EQ(pump.pump(), std::vector<C>{C::toggle_panel});
  EXPECT_TRUE(panel_->visible());

  // The pass keys in order; auto-repeat, the stick's arrows and Ctrl-T are not commands.
  push(key(panel_->window_id(), SDLK_SPACE));
  push(key(panel_->window_id(), SDLK_SPACE, 1));
  push(key(hud.window_id(), SDLK_UP));
  push(key(panel_->window_id(), SDLK_t, 0, KMOD_LCTRL));
  push(key(panel_->window_id(), SDLK_t));
  push(key(hud.window_id(), SDLK_ESCAPE));
  EXPECT_EQ(pump.pump(), (std::vector<C>{C::start_pause, C::trim_shot, C::abort}));
  EXPECT_TRUE(hud.open());

  // A resize of the panel's window reaches the panel, not the HUD.
  SDL_Event resize = window_event(panel_->window_id(), SDL_WINDOWEVENT_SIZE_CHANGED);
  resize.window.data1 = 800;
  resize.window.data2 = 600;
  push(resize);
  pump.pump();
  panel_->draw(healthy_view());
  EXPECT_EQ(panel_->read_frame().width, 800);
  EXPECT_EQ(hud.geometry().width_px, 640);

  // Closing the pilot's window ends the run, once.
  push(window_event(hud.window_id(), SDL_WINDOWEVENT_CLOSE));
  SDL_Event quit{};
  quit.type = SDL_QUIT;
  push(quit);
  EXPECT_EQ(pump.pump(), std::vector<C>{C::end_run});
  EXPECT_TRUE(pump.run_ended());
  EXPECT_FALSE(hud.open());
  EXPECT_TRUE(pump.pump().empty());
}


// The rating dialog (issue 14 item 3): while the pump captures typing, keys
// and text come back in order for the dialog, tagged with their window, and
// Space, T and Esc are no commands (they are a comment's); F1 and closing
// the pilot's window still are.
TEST_F(ConductorPanelRender, WhileTheRatingIsTypedKeysAndTextAreTheDialogsNotCommands) {
  HudRenderer hud(HudWindowOptions{640, 480});
  panel_->show();
  EventPump pump(hud, panel_.get());
  pump.pump();
  using C = ConductorCommand;
  pump.capture_typing(true);
  SDL_Event text{};
  text.type = SDL_TEXTINPUT;
  text.text.windowID = hud.window_id();
  std::snprintf(text.text.text, sizeof text.text.text, "%s", "t ");
  push(key(hud.window_id(), SDLK_SPACE));
  push(key(hud.window_id(), SDLK_t));
  push(text);
  push(key(hud.window_id(), SDLK_BACKSPACE, 1));  // Backspace repeats
  push(key(hud.window_id(), SDLK_y, 1));          // other keys do not
  push(key(panel_->window_id(), SDLK_ESCAPE));
  EXPECT_TRUE(pump.pump().empty());
  const std::vector<TypedInput>& t = pump.typed();
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].keycode, SDLK_SPACE);
  EXPECT_EQ(t[1].keycode, SDLK_t);
  EXPECT_TRUE(t[2].is_text);
  EXPECT_EQ(t[2].text, "t ");
  EXPECT_EQ(t[3].keycode, SDLK_BACKSPACE);
  EXPECT_FALSE(t[3].from_panel);
  EXPECT_EQ(t[4].keycode, SDLK_ESCAPE);
  EXPECT_TRUE(t[4].from_panel);
  push(key(hud.window_id(), SDLK_F1));
  EXPECT_EQ(pump.pump(), std::vector<C>{C::toggle_panel});
  EXPECT_TRUE(pump.typed().empty());
  pump.capture_typing(false);
  push(key(hud.window_id(), SDLK_SPACE));
  EXPECT_EQ(pump.pump(), std::vector<C>{C::start_pause});
  EXPECT_TRUE(pump.typed().empty());
}

// The pilot's card: the card's background over the whole window but for
// its text, the question in its colour; the same card drawn for a pass of
// another configuration is the same picture. The panel's text leads with
// the Rating section, the configuration in it.
TEST_F(ConductorPanelRender, ThePilotsCardAndThePanelsRatingSection) {
  HudRenderer hud(HudWindowOptions{640, 480});
  conduct::FlownPass a, b;
  a.planned_delay_s = 0.1;
  b.planned_delay_s = 0.3;
  b.compensation = "kalman";
  b.point_label = "1214";
  RatingConversation ca(a), cb(b);
  for (RatingConversation* c : {&ca, &cb})
    for (SDL_Keycode k : {SDLK_y, SDLK_y, SDLK_n}) c->key(k, KMOD_NONE);
  hud.draw_card(ca.pilot_card());
  const RgbImage pa = hud.read_frame();
  hud.draw_card(cb.pilot_card());
  const RgbImage pb = hud.read_frame();
  EXPECT_TRUE(pa.rgb == pb.rgb) << "the pilot's card differs with the configuration";
  int background = 0, question = 0;
  for (int y = 0; y < pa.height; ++y)
    for (int x = 0; x < pa.width; ++x) {
      background += pa.at(x, y) == card_palette::kBackground;
      question += pa.at(x, y) == card_palette::kQuestion;
    }
  EXPECT_GT(background, pa.width * pa.height * 8 / 10);
  EXPECT_GT(question, 100);  // the question's glyph cores

  ConductorView v = healthy_view();
  v.rating = cb.conductor_rating();
  panel_->draw(v);
  const auto lines = panel_lines(panel_->last_text());
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "Rating / state: pilot rating: " + cb.dialog().prompt());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "Rating / added delay: 300 ms planned, 0 ms achieved"), lines.end());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "Rating / compensation: kalman"), lines.end());
}

}  // namespace
}  // namespace reckon::station
