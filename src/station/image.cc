#include "station/image.h"

#include <stb_image_write.h>

#include "common/error.h"

namespace reckon::station {

void write_png(const RgbImage& image, const std::string& path) {
  const auto expected = 3ULL * static_cast<unsigned long long>(image.width) * static_cast<unsigned long long>(image.height);
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != expected)
    throw InputError("image", std::to_string(image.width) + "x" + std::to_string(image.height),
                     "is empty or its pixel buffer does not match its size");
  if (stbi_write_png(path.c_str(), image.width, image.height, 3, image.rgb.data(), 3 * image.width) == 0)
    throw InputError("screenshot", path, "cannot be written");
}

}  // namespace reckon::station
