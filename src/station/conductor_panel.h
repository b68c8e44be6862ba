#pragma once
// The flight-test conductor's panel (issue 13 items 3, 4 and 10): a second
// SDL window, apart from the pilot's HUD, showing a ConductorView (the
// configuration, the pass, the link, the frame timing, the stick, the
// recorder, the live score and the warnings) as Dear ImGui tables. The
// pilot's HUD shows none of this: the configuration stays blind to the pilot.
//
// It can go on another monitor (`display`, or a desktop position) and be
// hidden and shown while the station runs (F1 through EventPump, or closing
// its window, which hides it rather than ending the run). Like the HUD, it
// draws into an offscreen framebuffer, so a hidden panel still renders
// (tests, screenshots) and costs the same time. With Mesa's llvmpipe a
// 1000x640 panel frame takes about as long as a HUD frame (docs/station.md),
// so the loop draws it through draw_if_due(), a few times a second: numbers
// that change faster cannot be read anyway.
//
// Its own GL and ImGui contexts (gl_window.h): draw() makes them current,
// and HudRenderer::draw() makes the HUD's current, so the two alternate in
// one thread without sharing state.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "station/conductor_text.h"
#include "station/conductor_view.h"
#include "station/gl_window.h"  // DisplayUnavailable
#include "station/hud_palette.h"
#include "station/image.h"

union SDL_Event;

namespace reckon::station {

struct ConductorPanelOptions {
  int width_px = 1000;
  int height_px = 640;
  bool visible = true;
  // Centred on monitor `display` (SDL's index, 0 the first), unless x_px and
  // y_px place its top-left corner on the desktop (which spans all monitors).
  int display = 0;
  std::optional<int> x_px, y_px;
  float font_px = 16.0f;
  double refresh_hz = 5.0;  // draw_if_due()'s rate
  std::string title = "reckon conductor";
  // InputError naming the field: sizes 320..16384 x 240..16384, display >= 0,
  // x_px and y_px both given or neither, font 8..64 px, refresh 0.1..240 Hz.
  void validate() const;
};

namespace conductor_palette {
inline constexpr Rgb kBackground{22, 24, 28};
inline constexpr Rgb kTitle{110, 190, 255};
inline constexpr Rgb kLabel{160, 164, 170};
inline constexpr Rgb kNormal{235, 235, 235};
inline constexpr Rgb kCaution{255, 176, 0};
inline constexpr Rgb kAlarm{255, 40, 40};  // the only red on the panel
}  // namespace conductor_palette

class ConductorPanel {
 public:
  // DisplayUnavailable (gl_window.h) without a display or GL; InputError
  // for options, or for a `display` the machine does not have.
  explicit ConductorPanel(const ConductorPanelOptions& options = {});
  ~ConductorPanel();
  ConductorPanel(const ConductorPanel&) = delete;
  ConductorPanel& operator=(const ConductorPanel&) = delete;

  // Draws one frame of `view` (shown when the panel is visible).
  void draw(const ConductorView& view);
  // draw() at most refresh_hz times a second: the first call draws, later
  // ones once 1/refresh_hz has passed since the last drawn. now_s is the
  // loop's monotonic clock. Returns whether it drew. Call once per display frame.
  bool draw_if_due(const ConductorView& view, double now_s);
  int frames_drawn() const;
  // The text of the last frame drawn (format_conductor_view of its view).
  const PanelText& last_text() const;

  void show();
  void hide();
  void toggle();
  bool visible() const;

  // The last frame, read back: InputError before the first draw(); as a PNG,
  // InputError when the path cannot be written.
  RgbImage read_frame() const;
  void screenshot(const std::string& path) const;

  // Events, routed by EventPump: handle_event() resizes the frame with the
  // window, and a close request hides the panel (returns true); the run goes on.
  std::uint32_t window_id() const;
  bool handle_event(const SDL_Event& event);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reckon::station
