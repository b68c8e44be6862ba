#include "station/hud_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <SDL.h>
#include <SDL_opengl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "common/error.h"
#include "station/gl_window.h"
#include "station/card_draw.h"
#include "station/hud_draw.h"

namespace reckon::station {
namespace {

// Debian's fonts-dejavu-core (scripts/setup.sh); ImGui's built-in bitmap
// font stands in when it is missing.
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

GlWindowOptions window_options(const HudWindowOptions& o) {
  GlWindowOptions w;
  w.width_px = o.width_px;
  w.height_px = o.height_px;
  w.visible = o.visible;
  w.vsync = o.vsync;
  w.resizable = o.visible;
  w.title = o.title;
  return w;
}

}  // namespace

void HudWindowOptions::validate() const {
  HudGeometry{width_px, height_px, vertical_fov_rad}.validate();
}

struct HudRenderer::Impl {
  HudGeometry geometry;
  GlWindow window;
  HudFonts fonts;
  GLuint video_tex = 0;
  int video_w = 0, video_h = 0;
  bool closed = false;

  explicit Impl(const HudWindowOptions& o)
      : geometry{o.width_px, o.height_px, o.vertical_fov_rad}, window(window_options(o)) {}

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

  // Before the first frame: the OpenGL3 backend builds the font atlas's
  // texture in its first NewFrame.
  void load_fonts() {
    window.make_current();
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

  ~Impl() {
    if (video_tex) {
      window.make_current();
      glDeleteTextures(1, &video_tex);
    }
  }
};

// validate() first: no window is made for bad options.
HudRenderer::HudRenderer(const HudWindowOptions& options)
    : impl_((options.validate(), std::make_unique<Impl>(options))) {
  impl_->load_fonts();
}

HudRenderer::~HudRenderer() = default;

void HudRenderer::draw(const HudState& state, const RgbImage* video) {
  state.validate();
  Impl& m = *impl_;
  m.window.make_current();
  if (video) m.upload_video(*video);
  m.window.begin_frame();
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
  m.window.end_frame();
}

void HudRenderer::draw_card(const TextCard& card) {
  Impl& m = *impl_;
  m.window.begin_frame();
  draw_text_card(*ImGui::GetBackgroundDrawList(), m.geometry, card, m.fonts);
  m.window.end_frame();
}

int HudRenderer::frames_drawn() const { return impl_->window.frames_drawn(); }

RgbImage HudRenderer::read_frame() const { return impl_->window.read_frame(); }

void HudRenderer::screenshot(const std::string& path) const { write_png(read_frame(), path); }

std::uint32_t HudRenderer::window_id() const { return impl_->window.window_id(); }

bool HudRenderer::handle_event(const SDL_Event& e) {
  Impl& m = *impl_;
  m.window.process_event(e);
  if (e.type != SDL_WINDOWEVENT || e.window.windowID != m.window.window_id()) return false;
  if (e.window.event == SDL_WINDOWEVENT_CLOSE) {
    m.closed = true;
    return true;
  }
  if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
    HudGeometry resized = m.geometry;
    resized.width_px = e.window.data1;
    resized.height_px = e.window.data2;
    try {
      resized.validate();
    } catch (const InputError&) {
      return false;  // a window dragged below 16 px keeps its last good size
    }
    m.geometry = resized;
    m.window.resize(resized.width_px, resized.height_px);
  }
  return false;
}

bool HudRenderer::open() const { return !impl_->closed; }

bool HudRenderer::poll_events() {
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    handle_event(e);
    if (e.type == SDL_QUIT) impl_->closed = true;
  }
  return open();
}

const HudGeometry& HudRenderer::geometry() const { return impl_->geometry; }

std::string HudRenderer::gl_renderer() const { return impl_->window.gl_renderer(); }

std::string HudRenderer::video_driver() const { return impl_->window.video_driver(); }

}  // namespace reckon::station
