#pragma once
// The pilot's display: an SDL2 window with an OpenGL 3.3 core context, drawn
// with Dear ImGui's draw lists (Debian's libimgui-dev and its SDL2/OpenGL3
// backends). Each frame is drawn into an offscreen framebuffer object and,
// when the window is visible, copied to the window; so a hidden window
// (--headless, the tests under Xvfb) renders exactly the same pixels, and
// the last frame can be read back or written as a PNG at any time.
//
// It draws a HudState and nothing else: the synthetic out-front scene (sky,
// ground, horizon) moved by theta_D, the boresight, the task bars and their
// desired/adequate bands, the predicted-pitch steering bar, LINK LOST and a
// message, at the places layout_hud() gives, in hud_palette.h's colours.
#include <cstdint>
#include <memory>
#include <string>

#include "station/gl_window.h"  // DisplayUnavailable
#include "station/hud_geometry.h"
#include "station/hud_state.h"
#include "station/image.h"
#include "station/text_card.h"

union SDL_Event;

namespace reckon::station {

struct HudWindowOptions {
  int width_px = 1024;
  int height_px = 768;
  double vertical_fov_rad = kThesisVerticalFov_rad;
  bool visible = false;  // false: a hidden window, frames only offscreen
  bool vsync = false;    // a visible window may wait for the monitor's refresh
  std::string title = "reckon station";
  void validate() const;  // InputError naming the field
};

class HudRenderer {
 public:
  // DisplayUnavailable (gl_window.h) when there is no display or GL;
  // InputError for options.
  explicit HudRenderer(const HudWindowOptions& options = {});
  ~HudRenderer();
  HudRenderer(const HudRenderer&) = delete;
  HudRenderer& operator=(const HudRenderer&) = delete;

  // Draws one frame of `state` (validated: InputError naming the field) and
  // shows it when the window is visible. With `video` (the delayed camera
  // frame, Appendix C.4.1) the picture is uploaded as a texture and drawn
  // as the out-front background in place of the synthetic scene: scaled to
  // the window's height (the camera's 37 deg), centred, its aspect kept.
  void draw(const HudState& state, const RgbImage* video = nullptr);
  // Between passes: `card` on a dark background over the whole window (the
  // rating dialog, card_draw.h), shown and read back like a frame.
  void draw_card(const TextCard& card);
  int frames_drawn() const;

  // The last frame drawn, read back from the GPU; InputError before the
  // first draw().
  RgbImage read_frame() const;
  // read_frame() as a PNG; InputError when the path cannot be written.
  void screenshot(const std::string& path) const;

  // Events. With the conductor's panel open, SDL's one event queue is read
  // by EventPump (event_pump.h), which gives each event to the window it
  // belongs to through handle_event(). handle_event() resizes the frame
  // with the window and returns true when the event asks to close this
  // window; open() is false from then on.
  std::uint32_t window_id() const;
  bool handle_event(const SDL_Event& event);
  bool open() const;
  // A station with only this window: reads the whole queue through
  // handle_event() and returns open() (false also after SDL_QUIT). The
  // stick does not need it: StickInput polls its device.
  bool poll_events();

  const HudGeometry& geometry() const;
  std::string gl_renderer() const;   // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string video_driver() const;  // SDL's: "x11" under Xvfb, "offscreen" without X

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reckon::station
