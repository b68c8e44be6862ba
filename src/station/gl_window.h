#pragma once
// One SDL2 window with its own OpenGL 3.3 core context and its own Dear
// ImGui context (Debian's libimgui-dev 1.86 and its SDL2/OpenGL3 backends),
// drawn into an offscreen framebuffer object and, while shown, copied to the
// window. A hidden window renders exactly the same pixels, which can be read
// back at any time. The pilot's HUD (HudRenderer) and the conductor's panel
// (ConductorPanel) are each one of these.
//
// Two in one thread: ImGui 1.86's backends keep their state per ImGui
// context (io.BackendPlatformUserData / BackendRendererUserData; the only
// statics in imgui_impl_sdl.o and imgui_impl_opengl3.o are the performance
// counter's frequency and the GL function-pointer table, the same for every
// context), so every call here first makes this window's GL and ImGui
// contexts current (make_current()).
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "station/image.h"

union SDL_Event;

namespace reckon::station {

// No window or OpenGL context could be made here (no X display, no GL
// driver). The message carries SDL's reason.
class DisplayUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GlWindowOptions {
  int width_px = 1024;
  int height_px = 768;
  bool visible = false;  // false: created hidden; frames only offscreen
  bool vsync = false;
  bool resizable = true;
  // Where: at desktop pixels (x, y) when position_given (the desktop spans
  // all monitors), else centred on monitor `display` (SDL's index; 0 the first).
  int display = 0;
  int x = 0, y = 0;
  bool position_given = false;
  std::string title = "reckon";
};

class GlWindow {
 public:
  // DisplayUnavailable when no window or context can be made; InputError
  // naming "<title> display" when there is no such monitor.
  explicit GlWindow(const GlWindowOptions& options);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  void make_current() const;  // this window's GL context and ImGui context
  // begin_frame(): make_current, the backends' NewFrame, the frame sized to
  // the framebuffer object, ImGui::NewFrame. Then draw with ImGui; then
  // end_frame(): ImGui::Render into the framebuffer object, copy and swap
  // when shown, glFinish (so the call's duration is the render time).
  void begin_frame();
  void end_frame();
  int frames_drawn() const;

  RgbImage read_frame() const;  // InputError before the first frame

  int width_px() const;
  int height_px() const;
  // A new framebuffer object at this size (the last frame is gone).
  void resize(int width_px, int height_px);

  void show();
  void hide();
  bool visible() const;

  std::uint32_t window_id() const;  // SDL's id, to route events
  // Gives an event to this window's ImGui context (keys, mouse, focus).
  void process_event(const SDL_Event& event);

  std::string gl_renderer() const;
  std::string video_driver() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reckon::station
