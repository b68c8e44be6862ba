#pragma once
// The HUD's colours. Every symbol has its own, opaque and distinct from the
// scene's, so a frame read back from the GPU can be searched for one symbol
// by colour (hud_render_test.cc does).
#include <cstdint>

namespace reckon::station {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

namespace palette {
inline constexpr Rgb kSky{70, 130, 200};
inline constexpr Rgb kGroundNear{112, 86, 52};
inline constexpr Rgb kGroundFar{96, 74, 44};
inline constexpr Rgb kHorizon{235, 235, 235};
inline constexpr Rgb kBoresight{255, 255, 0};
inline constexpr Rgb kTaskBars{255, 0, 255};
inline constexpr Rgb kPredictedBar{0, 255, 0};
// A band is lit while the pilot is inside it, dim otherwise.
inline constexpr Rgb kDesiredLit{0, 255, 255};
inline constexpr Rgb kDesiredDim{0, 110, 120};
inline constexpr Rgb kAdequateLit{255, 160, 0};
inline constexpr Rgb kAdequateDim{130, 80, 0};
inline constexpr Rgb kLinkLost{255, 0, 0};
inline constexpr Rgb kMessage{255, 255, 255};
}  // namespace palette

}  // namespace reckon::station
