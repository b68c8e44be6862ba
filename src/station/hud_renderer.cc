#include "station/hud_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <SDL.h>
#include <SDL_opengl.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "common/error.h"
#include "station/hud_draw.h"

namespace reckon::station {
namespace {

// Debian's fonts-dejavu-core (scripts/setup.sh); ImGui's built-in bitmap
// font stands in when it is missing.
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

[[noreturn]] void unavailable(const std::string& what) {
  throw DisplayUnavailable(what + ": " + SDL_GetError() +
                           " (a HUD needs an X display with OpenGL 3.3; under CI .ci/run starts Xvfb)");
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

void HudWindowOptions::validate() const {
  HudGeometry{width_px, height_px, vertical_fov_rad}.validate();
}

struct HudRenderer::Impl {
  HudGeometry geometry;
  bool visible = false;
  SDL_Window* window = nullptr;
  SDL_GLContext gl = nullptr;
  ImGuiContext* imgui = nullptr;
  bool sdl_backend = false, gl_backend = false;
  HudFonts fonts;
  GLuint fbo = 0, colour_rb = 0;
  GLuint video_tex = 0;
  int video_w = 0, video_h = 0;
  int frames = 0;

  // The camera frame into a texture: storage made once per size, then
  // each frame is a sub-image upload.
  void upload_video(const RgbImage& v) {
    RECKON_DEMAND(v.width > 0 && v.height > 0 &&
                      v.rgb.size() == 3 * static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.height),
                  "a video frame holds 3 bytes per pixel");
    if (!video_tex) glGenTextures(1, &video_tex);
    glBindTexture(GL_TEXTURE_2D, video_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // RgbImage rows are packed
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (v.width != video_w || v.height != video_h) {
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, v.width, v.height, 0, GL_RGB, GL_UNSIGNED_BYTE, v.rgb.data());
      video_w = v.width;
      video_h = v.height;
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, v.width, v.height, GL_RGB, GL_UNSIGNED_BYTE, v.rgb.data());
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  }

  void make_current() const {
    SDL_GL_MakeCurrent(window, gl);
    ImGui::SetCurrentContext(imgui);
  }

  // The offscreen target every frame is drawn into, at the window's size.
  void make_framebuffer() {
    if (fbo) {
      glDeleteFramebuffers(1, &fbo);
      glDeleteRenderbuffers(1, &colour_rb);
    }
    glGenRenderbuffers(1, &colour_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, geometry.width_px, geometry.height_px);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw DisplayUnavailable("the OpenGL driver cannot make a " + std::to_string(geometry.width_px) + "x" +
                               std::to_string(geometry.height_px) + " RGBA8 framebuffer");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    frames = 0;  // a new target holds no frame yet
  }

  void load_fonts() {
    ImGuiIO& io = ImGui::GetIO();
    fonts.large_px = static_cast<float>(std::max(16.0, geometry.height_px / 10.0));
    fonts.small_px = static_cast<float>(std::max(13.0, geometry.height_px / 30.0));
    if (std::filesystem::exists(kFontPath)) {
      fonts.large = io.Fonts->AddFontFromFileTTF(kFontPath, fonts.large_px);
      fonts.small = io.Fonts->AddFontFromFileTTF(kFontPath, fonts.small_px);
    }
    if (!fonts.large || !fonts.small) {
      fonts.large = fonts.small = io.Fonts->AddFontDefault();
    }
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
      if (video_tex) glDeleteTextures(1, &video_tex);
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
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  }
};

HudRenderer::HudRenderer(const HudWindowOptions& options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  Impl& m = *impl_;
  m.geometry = {options.width_px, options.height_px, options.vertical_fov_rad};
  m.visible = options.visible;
  init_video(m.visible);
  try {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    const Uint32 flags = SDL_WINDOW_OPENGL | (m.visible ? SDL_WINDOW_SHOWN | SDL_WINDOW_RESIZABLE : SDL_WINDOW_HIDDEN);
    m.window = SDL_CreateWindow(options.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                options.width_px, options.height_px, flags);
    if (!m.window) unavailable("no OpenGL window");
    m.gl = SDL_GL_CreateContext(m.window);
    if (!m.gl) unavailable("no OpenGL 3.3 core context");
    SDL_GL_MakeCurrent(m.window, m.gl);
    SDL_GL_SetSwapInterval(options.vsync ? 1 : 0);
    m.make_framebuffer();

    IMGUI_CHECKVERSION();
    m.imgui = ImGui::CreateContext();
    ImGui::SetCurrentContext(m.imgui);
    ImGui::GetIO().IniFilename = nullptr;  // a pilot's display keeps no imgui.ini
    ImGui::GetIO().LogFilename = nullptr;
    m.load_fonts();
    m.sdl_backend = ImGui_ImplSDL2_InitForOpenGL(m.window, m.gl);
    m.gl_backend = ImGui_ImplOpenGL3_Init("#version 330 core");
    if (!m.sdl_backend || !m.gl_backend) unavailable("Dear ImGui's SDL2/OpenGL3 backends did not start");
  } catch (...) {
    m.shutdown();
    throw;
  }
}

HudRenderer::~HudRenderer() { impl_->shutdown(); }

void HudRenderer::draw(const HudState& state, const RgbImage* video) {
  state.validate();
  Impl& m = *impl_;
  m.make_current();
  if (video) m.upload_video(*video);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  // The frame is the framebuffer object's size, whatever the window manager
  // did to the window (or whether it is shown at all).
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(m.geometry.width_px), static_cast<float>(m.geometry.height_px));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  ImGui::NewFrame();
  ImDrawList& list = *ImGui::GetBackgroundDrawList();
  if (video) {
    // The camera's vertical field of view fills the height, as the scene's does.
    const float h = static_cast<float>(m.geometry.height_px);
    const float w = h * static_cast<float>(video->width) / static_cast<float>(video->height);
    const float x0 = 0.5f * (static_cast<float>(m.geometry.width_px) - w);
    list.AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(m.video_tex)), ImVec2(x0, 0.0f),
                  ImVec2(x0 + w, h));
  }
  draw_hud(list, m.geometry, state, m.fonts, video == nullptr);
  ImGui::Render();

  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  glViewport(0, 0, m.geometry.width_px, m.geometry.height_px);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (m.visible) {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(m.window, &w, &h);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, m.geometry.width_px, m.geometry.height_px, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    SDL_GL_SwapWindow(m.window);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // Done when it returns: the frame time is the render time, and frames of
  // a hidden window cannot pile up in the driver's queue.
  glFinish();
  ++m.frames;
}

int HudRenderer::frames_drawn() const { return impl_->frames; }

RgbImage HudRenderer::read_frame() const {
  const Impl& m = *impl_;
  if (m.frames == 0) throw InputError("screenshot", "no frame", "nothing has been drawn yet");
  m.make_current();
  RgbImage image;
  image.width = m.geometry.width_px;
  image.height = m.geometry.height_px;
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

void HudRenderer::screenshot(const std::string& path) const { write_png(read_frame(), path); }

bool HudRenderer::poll_events() {
  Impl& m = *impl_;
  m.make_current();
  bool open = true;
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    ImGui_ImplSDL2_ProcessEvent(&e);
    if (e.type == SDL_QUIT) open = false;
    if (e.type == SDL_WINDOWEVENT && e.window.windowID == SDL_GetWindowID(m.window)) {
      if (e.window.event == SDL_WINDOWEVENT_CLOSE) open = false;
      if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
        HudGeometry resized = m.geometry;
        resized.width_px = e.window.data1;
        resized.height_px = e.window.data2;
        try {
          resized.validate();
        } catch (const InputError&) {
          continue;  // a window dragged below 16 px keeps its last good size
        }
        m.geometry = resized;
        m.make_framebuffer();
      }
    }
  }
  return open;
}

const HudGeometry& HudRenderer::geometry() const { return impl_->geometry; }

std::string HudRenderer::gl_renderer() const {
  impl_->make_current();
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "";
}

std::string HudRenderer::video_driver() const {
  const char* d = SDL_GetCurrentVideoDriver();
  return d ? d : "";
}

}  // namespace reckon::station
