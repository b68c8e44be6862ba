#include "link/crc.h"

namespace reckon::link {

std::uint16_t crc_accumulate(const std::uint8_t* bytes, std::size_t n, std::uint16_t crc) {
  for (std::size_t i = 0; i < n; ++i) crc = crc_accumulate(bytes[i], crc);
  return crc;
}

std::uint16_t crc_accumulate(std::string_view text, std::uint16_t crc) {
  for (char c : text) crc = crc_accumulate(static_cast<std::uint8_t>(c), crc);
  return crc;
}

}  // namespace reckon::link
