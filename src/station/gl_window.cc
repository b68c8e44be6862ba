#include "station/gl_window.h"

#define GL_GLEXT_PROTOTYPES 1
#include <SDL.h>
#include <SDL_opengl.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace reckon::station {
namespace {

[[noreturn]] void unavailable(const std::string& what) {
  throw DisplayUnavailable(what + ": " + SDL_GetError() +
                           " (a station window needs an X display with OpenGL 3.3; under CI .ci/run starts Xvfb)");
}

bool forced_driver() {
  const char* d = SDL_GetHint(SDL_HINT_VIDEODRIVER);
  return d && *d;
}

// SDL's video subsystem on the display there is. A loaded X server can
// refuse a connection for a moment (connect() gives EAGAIN); SDL then falls
// through to its EGL "offscreen" driver, which draws the same pixels but
// shows nothing. So while $DISPLAY names a server, a few tries are made
// before the offscreen driver is accepted, and a visible window never takes it.
void init_video(bool visible) {
  const bool have_x = std::getenv("DISPLAY") && *std::getenv("DISPLAY");
  for (int attempt = 0;; ++attempt) {
    const bool up = SDL_InitSubSystem(SDL_INIT_VIDEO) == 0;
    const bool offscreen = up && std::string_view(SDL_GetCurrentVideoDriver()) == "offscreen";
    if (up && (!offscreen || !have_x || forced_driver())) return;
    if (attempt == 9) {
      if (up && !visible) return;  // hidden: the offscreen driver draws the same frame
      if (up) SDL_QuitSubSystem(SDL_INIT_VIDEO);
      unavailable(up ? "a visible window needs a display, and " + std::string(std::getenv("DISPLAY")) +
                           " did not answer"
                     : "no video device");
    }
    if (up) SDL_QuitSubSystem(SDL_INIT_VIDEO);
    SDL_Delay(100);
  }
}

}  // namespace

struct GlWindow::Impl {
  int width = 0, height = 0;
  bool visible = false;
  SDL_Window* window = nullptr;
  SDL_GLContext gl = nullptr;
  ImGuiContext* imgui = nullptr;
  bool video_up = false, sdl_backend = false, gl_backend = false;
  GLuint fbo = 0, colour_rb = 0;
  int frames = 0;

  void make_current() const {
    SDL_GL_MakeCurrent(window, gl);
    ImGui::SetCurrentContext(imgui);
  }

  // The offscreen target every frame is drawn into.
  void make_framebuffer() {
    if (fbo) {
      glDeleteFramebuffers(1, &fbo);
      glDeleteRenderbuffers(1, &colour_rb);
    }
    glGenRenderbuffers(1, &colour_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw DisplayUnavailable("the OpenGL driver cannot make a " + std::to_string(width) + "x" +
                               std::to_string(height) + " RGBA8 framebuffer");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    frames = 0;  // a new target holds no frame yet
  }

  void shutdown() {
    if (imgui) {
      make_current();
      if (gl_backend) ImGui_ImplOpenGL3_Shutdown();
      if (sdl_backend) ImGui_ImplSDL2_Shutdown();
      ImGui::DestroyContext(imgui);
      imgui = nullptr;
    }
    if (gl) {
      SDL_GL_MakeCurrent(window, gl);
      if (fbo) {
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &colour_rb);
      }
      SDL_GL_DeleteContext(gl);
      gl = nullptr;
    }
    if (window) {
      SDL_DestroyWindow(window);
      window = nullptr;
    }
    if (video_up) SDL_QuitSubSystem(SDL_INIT_VIDEO);
    video_up = false;
  }
};

GlWindow::GlWindow(const GlWindowOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.width = options.width_px;
  m.height = options.height_px;
  m.visible = options.visible;
  init_video(m.visible);
  m.video_up = true;
  try {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    const Uint32 flags = SDL_WINDOW_OPENGL | (m.visible ? SDL_WINDOW_SHOWN : SDL_WINDOW_HIDDEN) |
                         (options.resizable ? static_cast<Uint32>(SDL_WINDOW_RESIZABLE) : 0u);
    const int displays = SDL_GetNumVideoDisplays();
    if (!options.position_given && (options.display < 0 || options.display >= std::max(displays, 1)))
      throw InputError(options.title + " display", std::to_string(options.display),
                       "there " + std::string(displays == 1 ? "is 1 display" : "are " + std::to_string(displays) + " displays") +
                           ", numbered from 0");
    const int centred = static_cast<int>(SDL_WINDOWPOS_CENTERED_DISPLAY(options.display));
    const int x = options.position_given ? options.x : centred;
    const int y = options.position_given ? options.y : centred;
    m.window = SDL_CreateWindow(options.title.c_str(), x, y, m.width, m.height, flags);
    if (!m.window) unavailable("no OpenGL window");
    m.gl = SDL_GL_CreateContext(m.window);
    if (!m.gl) unavailable("no OpenGL 3.3 core context");
    SDL_GL_MakeCurrent(m.window, m.gl);
    SDL_GL_SetSwapInterval(options.vsync ? 1 : 0);
    m.make_framebuffer();

    IMGUI_CHECKVERSION();
    m.imgui = ImGui::CreateContext();
    ImGui::SetCurrentContext(m.imgui);
    ImGui::GetIO().IniFilename = nullptr;  // a station keeps no imgui.ini
    ImGui::GetIO().LogFilename = nullptr;
    m.sdl_backend = ImGui_ImplSDL2_InitForOpenGL(m.window, m.gl);
    m.gl_backend = ImGui_ImplOpenGL3_Init("#version 330 core");
    if (!m.sdl_backend || !m.gl_backend) unavailable("Dear ImGui's SDL2/OpenGL3 backends did not start");
  } catch (...) {
    m.shutdown();
    throw;
  }
}

GlWindow::~GlWindow() { impl_->shutdown(); }

void GlWindow::make_current() const { impl_->make_current(); }

void GlWindow::begin_frame() {
  Impl& m = *impl_;
  m.make_current();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  // The frame is the framebuffer object's size, whatever the window manager
  // did to the window (or whether it is shown at all).
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(m.width), static_cast<float>(m.height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  ImGui::NewFrame();
}

void GlWindow::end_frame() {
  Impl& m = *impl_;
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  glViewport(0, 0, m.width, m.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (m.visible) {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(m.window, &w, &h);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    SDL_GL_SwapWindow(m.window);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // Done when it returns: the frame time is the render time, and frames of
  // a hidden window cannot pile up in the driver's queue.
  glFinish();
  ++m.frames;
}

int GlWindow::frames_drawn() const { return impl_->frames; }

RgbImage GlWindow::read_frame() const {
  const Impl& m = *impl_;
  if (m.frames == 0) throw InputError("screenshot", "no frame", "nothing has been drawn yet");
  m.make_current();
  RgbImage image;
  image.width = m.width;
  image.height = m.height;
  const auto row_bytes = 3 * static_cast<std::size_t>(image.width);
  std::vector<std::uint8_t> bottom_up(row_bytes * static_cast<std::size_t>(image.height));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width, image.height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  // OpenGL's rows start at the bottom; an image's at the top.
  image.rgb.resize(bottom_up.size());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(row_bytes * static_cast<std::size_t>(image.height - 1 - y)),
                row_bytes, image.rgb.begin() + static_cast<std::ptrdiff_t>(row_bytes * static_cast<std::size_t>(y)));
  return image;
}

int GlWindow::width_px() const { return impl_->width; }
int GlWindow::height_px() const { return impl_->height; }

void GlWindow::resize(int width_px, int height_px) {
  Impl& m = *impl_;
  RECKON_DEMAND(width_px > 0 && height_px > 0, "a framebuffer has a positive size");
  m.make_current();
  m.width = width_px;
  m.height = height_px;
  m.make_framebuffer();
}

void GlWindow::show() {
  SDL_ShowWindow(impl_->window);
  impl_->visible = true;
}

void GlWindow::hide() {
  SDL_HideWindow(impl_->window);
  impl_->visible = false;
}

bool GlWindow::visible() const { return impl_->visible; }

std::uint32_t GlWindow::window_id() const { return SDL_GetWindowID(impl_->window); }

void GlWindow::process_event(const SDL_Event& event) {
  // Only the ImGui context: its SDL backend reads SDL's event, no GL call.
  ImGui::SetCurrentContext(impl_->imgui);
  ImGui_ImplSDL2_ProcessEvent(&event);
}

std::string GlWindow::gl_renderer() const {
  impl_->make_current();
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "";
}

std::string GlWindow::video_driver() const {
  const char* d = SDL_GetCurrentVideoDriver();
  return d ? d : "";
}

}  // namespace reckon::station
