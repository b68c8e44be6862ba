#pragma once
// CRC-16/MCRF4XX (the "X.25" checksum of MAVLink), criteria.md section 8.1.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace reckon::link {

inline constexpr std::uint16_t kCrcInit = 0xFFFF;

// One byte into the running checksum (mavlink/c_library_v2 checksum.h).
constexpr std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc) {
  auto tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(crc & 0xFF));
  tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

std::uint16_t crc_accumulate(const std::uint8_t* bytes, std::size_t n, std::uint16_t crc);
std::uint16_t crc_accumulate(std::string_view text, std::uint16_t crc);

}  // namespace reckon::link
