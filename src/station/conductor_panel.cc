#include "station/conductor_panel.h"

#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "station/gl_window.h"

namespace reckon::station {
namespace {

// Debian's fonts-dejavu-core (scripts/setup.sh): proportional labels and
// titles, monospaced values so numbers stay in place from frame to frame.
constexpr const char* kSansPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
constexpr const char* kMonoPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

ImVec4 colour(Rgb c) { return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f); }

ImVec4 colour(Emphasis e) {
  switch (e) {
    case Emphasis::caution: return colour(conductor_palette::kCaution);
    case Emphasis::alarm: return colour(conductor_palette::kAlarm);
    case Emphasis::normal: break;
  }
  return colour(conductor_palette::kNormal);
}

GlWindowOptions window_options(const ConductorPanelOptions& o) {
  GlWindowOptions w;
  w.width_px = o.width_px;
  w.height_px = o.height_px;
  w.visible = o.visible;
  w.resizable = true;
  w.display = o.display;
  w.position_given = o.x_px.has_value();
  w.x = o.x_px.value_or(0);
  w.y = o.y_px.value_or(0);
  w.title = o.title;
  return w;
}

}  // namespace

void ConductorPanelOptions::validate() const {
  if (width_px < 320 || width_px > 16384)
    throw InputError("conductor panel width_px", std::to_string(width_px), "must be 320 to 16384");
  if (height_px < 240 || height_px > 16384)
    throw InputError("conductor panel height_px", std::to_string(height_px), "must be 240 to 16384");
  if (display < 0) throw InputError("conductor panel display", std::to_string(display), "must be 0 or more");
  if (x_px.has_value() != y_px.has_value())
    throw InputError(x_px ? "conductor panel y_px" : "conductor panel x_px", "missing",
                     "a position needs both x_px and y_px");
  if (!(font_px >= 8.0f && font_px <= 64.0f))
    throw InputError("conductor panel font_px", format_number(font_px), "must be 8 to 64");
  if (!(refresh_hz >= 0.1 && refresh_hz <= 240.0))
    throw InputError("conductor panel refresh_hz", format_number(refresh_hz), "must be 0.1 to 240");
}

struct ConductorPanel::Impl {
  GlWindow window;
  ImFont* sans = nullptr;
  ImFont* bold = nullptr;
  ImFont* mono = nullptr;
  PanelText text;
  double period_s = 0.2;
  std::optional<double> last_drawn_s;

  explicit Impl(const ConductorPanelOptions& o) : window(window_options(o)), period_s(1.0 / o.refresh_hz) {
    window.make_current();
    ImGuiIO& io = ImGui::GetIO();
    // One font texel per pixel: glyph stems keep the exact colour.
    ImFontConfig config;
    config.OversampleH = 1;
    config.OversampleV = 1;
    config.PixelSnapH = true;
    auto load = [&](const char* path) {
      return std::filesystem::exists(path) ? io.Fonts->AddFontFromFileTTF(path, o.font_px, &config) : nullptr;
    };
    sans = load(kSansPath);
    bold = load(kBoldPath);
    mono = load(kMonoPath);
    if (!sans || !bold || !mono) sans = bold = mono = io.Fonts->AddFontDefault();
    io.FontDefault = sans;

    ImGuiStyle& style = ImGui::GetStyle();
    ImGui::StyleColorsDark(&style);
    style.WindowRounding = 0.0f;
    style.WindowBorderSize = 0.0f;
    style.Colors[ImGuiCol_WindowBg] = colour(conductor_palette::kBackground);
    style.Colors[ImGuiCol_TableRowBg] = ImVec4(0, 0, 0, 0);
    style.Colors[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.04f);
  }

  void draw_section(const PanelSection& s) {
    ImGui::PushFont(bold);
    ImGui::PushStyleColor(ImGuiCol_Text, colour(conductor_palette::kTitle));
    ImGui::TextUnformatted(s.title.c_str());
    ImGui::PopStyleColor();
    ImGui::PopFont();
    if (ImGui::BeginTable(s.title.c_str(), 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableSetupColumn("label", ImGuiTableColumnFlags_WidthFixed, 11.0f * ImGui::GetFontSize());
      ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
      for (const PanelRow& r : s.rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::PushStyleColor(ImGuiCol_Text, colour(conductor_palette::kLabel));
        ImGui::TextUnformatted(r.label.c_str());
        ImGui::PopStyleColor();
        ImGui::TableNextColumn();
        ImGui::PushFont(mono);
        ImGui::PushStyleColor(ImGuiCol_Text, colour(r.emphasis));
        ImGui::TextWrapped("%s", r.value.c_str());  // a long status line wraps in its cell
        ImGui::PopStyleColor();
        ImGui::PopFont();
      }
      ImGui::EndTable();
    }
    ImGui::Spacing();
  }

  void draw(const ConductorView& view) {
    text = format_conductor_view(view);
    window.begin_frame();
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(io.DisplaySize);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::Begin("conductor", nullptr, flags);
    // The warnings first, where the conductor looks.
    ImGui::PushFont(bold);
    if (text.warnings.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, colour(conductor_palette::kLabel));
      ImGui::TextUnformatted("no warnings");
    } else {
      ImGui::PushStyleColor(ImGuiCol_Text, colour(conductor_palette::kAlarm));
      for (const auto& w : text.warnings) ImGui::TextWrapped("%s", w.c_str());
    }
    ImGui::PopStyleColor();
    ImGui::PopFont();
    ImGui::Separator();
    // A pass being rated: above everything, full width.
    for (const PanelSection& s : text.rating) {
      draw_section(s);
      ImGui::Separator();
    }
    // Two columns: what is flown (configuration, pass, link, score) on the
    // left; how the station is doing (frame timing, stick, recorder) on the right.
    if (ImGui::BeginTable("columns", 2, ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_PadOuterX)) {
      const std::size_t n = text.sections.size();
      ImGui::TableNextColumn();
      for (std::size_t i = 0; i < n; ++i)
        if (i < 3 || i + 1 == n) draw_section(text.sections[i]);
      ImGui::TableNextColumn();
      for (std::size_t i = 3; i + 1 < n; ++i) draw_section(text.sections[i]);
      ImGui::EndTable();
    }
    ImGui::End();
    window.end_frame();
  }
};

ConductorPanel::ConductorPanel(const ConductorPanelOptions& options)
    : impl_((options.validate(), std::make_unique<Impl>(options))) {}

ConductorPanel::~ConductorPanel() = default;

void ConductorPanel::draw(const ConductorView& view) { impl_->draw(view); }

bool ConductorPanel::draw_if_due(const ConductorView& view, double now_s) {
  Impl& m = *impl_;
  RECKON_DEMAND(std::isfinite(now_s), "the loop's clock is finite");
  // 1 us of slack: a 30 Hz clock's k/30 must not miss a 5 Hz slot by round-off.
  if (m.last_drawn_s && now_s + 1e-6 < *m.last_drawn_s + m.period_s) return false;
  m.draw(view);
  m.last_drawn_s = now_s;
  return true;
}
int ConductorPanel::frames_drawn() const { return impl_->window.frames_drawn(); }
const PanelText& ConductorPanel::last_text() const { return impl_->text; }

void ConductorPanel::show() { impl_->window.show(); }
void ConductorPanel::hide() { impl_->window.hide(); }
void ConductorPanel::toggle() { visible() ? hide() : show(); }
bool ConductorPanel::visible() const { return impl_->window.visible(); }

RgbImage ConductorPanel::read_frame() const { return impl_->window.read_frame(); }
void ConductorPanel::screenshot(const std::string& path) const { write_png(read_frame(), path); }

std::uint32_t ConductorPanel::window_id() const { return impl_->window.window_id(); }

bool ConductorPanel::handle_event(const SDL_Event& e) {
  GlWindow& w = impl_->window;
  w.process_event(e);
  if (e.type != SDL_WINDOWEVENT || e.window.windowID != w.window_id()) return false;
  if (e.window.event == SDL_WINDOWEVENT_CLOSE) {
    w.hide();
    return true;
  }
  // A window dragged below 64 px keeps its last size.
  if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED && e.window.data1 >= 64 && e.window.data2 >= 64)
    w.resize(e.window.data1, e.window.data2);
  return false;
}

}  // namespace reckon::station
