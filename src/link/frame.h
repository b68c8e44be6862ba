#pragma once
// MAVLink 2 framing (criteria.md section 8.1): encoding with trailing-zero
// truncation, and a resynchronising parser that counts what it drops.
#include <cstdint>
#include <span>
#include <vector>

#include "link/messages.h"

namespace reckon::link {

inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kFlagSigned = 0x01;
inline constexpr std::size_t kHeaderBytes = 10;  // magic .. msgid
inline constexpr std::size_t kSignatureBytes = 13;
inline constexpr std::size_t kMaxFrame = kHeaderBytes + kMaxPayload + 2 + kSignatureBytes;  // 280

// Writes one unsigned frame of m (its seq/sysid/compid) into out, returns its
// size (12 + truncated payload length).
std::size_t encode_frame(const Message& m, std::span<std::uint8_t, kMaxFrame> out);
std::vector<std::uint8_t> encode_frame(const Message& m);

// Counts of input the parser threw away.
struct DropCounts {
  std::uint64_t bad_crc = 0;      // checksum mismatch (or corrupted header)
  std::uint64_t truncated = 0;    // a frame cut off by the end of its datagram
  std::uint64_t unknown_id = 0;   // a message id not in the table (frame skipped whole)
  std::uint64_t signed_frames = 0;  // frames with the signing flag, skipped whole
  std::uint64_t bad_flags = 0;    // unknown incompat_flags bits
  std::uint64_t garbage_bytes = 0;  // bytes skipped while looking for a magic byte
};

// Feed bytes, then call next() until it returns false. In stream mode a frame
// may be split across feeds; in datagram mode (feed_datagram) a frame still
// incomplete at the end of the datagram counts as truncated and the parser
// looks for frames after its magic byte. A bad checksum drops only the magic
// byte, so a real frame hidden behind garbage is still found.
class FrameParser {
 public:
  FrameParser();
  void feed(std::span<const std::uint8_t> bytes);
  void feed_datagram(std::span<const std::uint8_t> bytes);
  bool next(Message& out);

  const DropCounts& dropped() const { return dropped_; }
  std::uint64_t frames_ok() const { return frames_ok_; }

 private:
  void compact();
  // Whether a complete, CRC-valid frame of a known message starts at pos.
  enum class Candidate { no, yes, need_more };
  Candidate frame_at(std::size_t pos) const;
  std::vector<std::uint8_t> buf_;
  std::size_t begin_ = 0;  // first unconsumed byte
  bool datagram_end_ = false;
  DropCounts dropped_;
  std::uint64_t frames_ok_ = 0;
};

}  // namespace reckon::link
