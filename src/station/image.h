#pragma once
// An RGB frame read back from the renderer, top row first, and its PNG file.
#include <cstdint>
#include <string>
#include <vector>

#include "station/hud_palette.h"

namespace reckon::station {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, rows top to bottom

  Rgb at(int x, int y) const {
    const auto i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Writes a PNG (stb_image_write). InputError naming `path` when the file
// cannot be written, or the image is empty or inconsistent.
void write_png(const RgbImage& image, const std::string& path);

}  // namespace reckon::station
