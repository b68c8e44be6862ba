#include "link/frame.h"

#include <algorithm>
#include <cstring>

#include "link/crc.h"

namespace reckon::link {

std::size_t encode_frame(const Message& m, std::span<std::uint8_t, kMaxFrame> out) {
  // Trailing zeros are stripped, but never the first payload byte.
  std::size_t len = m.def->length;
  while (len > 1 && m.payload[len - 1] == 0) --len;
  out[0] = kMagicV2;
  out[1] = static_cast<std::uint8_t>(len);
  out[2] = 0;  // incompat_flags: unsigned
  out[3] = 0;  // compat_flags
  out[4] = m.seq;
  out[5] = m.sysid;
  out[6] = m.compid;
  out[7] = static_cast<std::uint8_t>(m.def->id & 0xFF);
  out[8] = static_cast<std::uint8_t>((m.def->id >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((m.def->id >> 16) & 0xFF);
  std::memcpy(out.data() + kHeaderBytes, m.payload.data(), len);
  std::uint16_t crc = crc_accumulate(out.data() + 1, kHeaderBytes - 1 + len, kCrcInit);
  crc = crc_accumulate(m.def->crc_extra, crc);
  out[kHeaderBytes + len] = static_cast<std::uint8_t>(crc & 0xFF);
  out[kHeaderBytes + len + 1] = static_cast<std::uint8_t>(crc >> 8);
  return kHeaderBytes + len + 2;
}

std::vector<std::uint8_t> encode_frame(const Message& m) {
  std::array<std::uint8_t, kMaxFrame> buf;
  std::size_t n = encode_frame(m, std::span<std::uint8_t, kMaxFrame>(buf));
  return {buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n)};
}

FrameParser::FrameParser() { buf_.reserve(4096); }

void FrameParser::compact() {
  if (begin_ == 0) return;
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(begin_));
  begin_ = 0;
}

void FrameParser::feed(std::span<const std::uint8_t> bytes) {
  compact();
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  datagram_end_ = false;
}

void FrameParser::feed_datagram(std::span<const std::uint8_t> bytes) {
  feed(bytes);
  datagram_end_ = true;
}

FrameParser::Candidate FrameParser::frame_at(std::size_t pos) const {
  const std::size_t avail = buf_.size() - pos;
  const Candidate incomplete = datagram_end_ ? Candidate::no : Candidate::need_more;
  if (avail < kHeaderBytes) return incomplete;
  const std::uint8_t* f = buf_.data() + pos;
  const std::size_t len = f[1];
  if (f[2] & ~kFlagSigned) return Candidate::no;
  const MessageDef* def = find_message(f[7] | (static_cast<std::uint32_t>(f[8]) << 8) | (static_cast<std::uint32_t>(f[9]) << 16));
  if (!def) return Candidate::no;
  if (avail < kHeaderBytes + len + 2) return incomplete;
  std::uint16_t crc = crc_accumulate(f + 1, kHeaderBytes - 1 + len, kCrcInit);
  crc = crc_accumulate(def->crc_extra, crc);
  return crc == static_cast<std::uint16_t>(f[kHeaderBytes + len] | (f[kHeaderBytes + len + 1] << 8)) ? Candidate::yes
                                                                                                      : Candidate::no;
}

bool FrameParser::next(Message& out) {
  while (true) {
    const std::uint8_t* base = buf_.data();
    std::size_t end = buf_.size();
    // Skip to the next magic byte.
    const std::uint8_t* magic = std::find(base + begin_, base + end, kMagicV2);
    dropped_.garbage_bytes += static_cast<std::uint64_t>(magic - (base + begin_));
    begin_ = static_cast<std::size_t>(magic - base);
    const std::size_t avail = end - begin_;
    if (avail == 0) {
      buf_.clear();
      begin_ = 0;
      return false;
    }
    const std::uint8_t* f = base + begin_;
    if (avail < kHeaderBytes) {
      if (!datagram_end_) return false;
      ++dropped_.truncated;
      ++begin_;
      continue;
    }
    const std::uint8_t len = f[1], flags = f[2];
    if (flags & ~kFlagSigned) {
      ++dropped_.bad_flags;
      ++begin_;
      continue;
    }
    const bool is_signed = flags & kFlagSigned;
    const std::size_t total = kHeaderBytes + len + 2 + (is_signed ? kSignatureBytes : 0);
    if (avail < total) {
      if (!datagram_end_) return false;
      ++dropped_.truncated;
      ++begin_;
      continue;
    }
    const std::uint32_t msgid = f[7] | (static_cast<std::uint32_t>(f[8]) << 8) | (static_cast<std::uint32_t>(f[9]) << 16);
    const MessageDef* def = find_message(msgid);
    if (!def) {
      // Its CRC_EXTRA is unknown, so it cannot be checked: skip it whole, as
      // real vehicles send many messages reckon does not decode -- unless a
      // checked frame starts inside it, which means this "header" was garbage.
      // (In a stream, wait until such a frame is complete before deciding, so
      // the result does not depend on where the stream was cut.)
      std::size_t skip = total;
      for (std::size_t i = 1; i < total; ++i) {
        if (f[i] != kMagicV2) continue;
        const Candidate c = frame_at(begin_ + i);
        if (c == Candidate::need_more) return false;
        if (c == Candidate::yes) {
          skip = i;
          break;
        }
      }
      ++dropped_.unknown_id;
      begin_ += skip;
      continue;
    }
    std::uint16_t crc = crc_accumulate(f + 1, kHeaderBytes - 1 + len, kCrcInit);
    crc = crc_accumulate(def->crc_extra, crc);
    const std::uint16_t wire = static_cast<std::uint16_t>(f[kHeaderBytes + len] | (f[kHeaderBytes + len + 1] << 8));
    if (crc != wire) {
      ++dropped_.bad_crc;
      ++begin_;
      continue;
    }
    if (is_signed) {
      // Signature checking needs a shared key reckon does not have.
      ++dropped_.signed_frames;
      begin_ += total;
      continue;
    }
    // Zero-fill, then copy what arrived; bytes beyond the known length (newer
    // extensions) are ignored.
    out.def = def;
    out.seq = f[4];
    out.sysid = f[5];
    out.compid = f[6];
    out.payload.fill(0);
    std::memcpy(out.payload.data(), f + kHeaderBytes, std::min<std::size_t>(len, def->length));
    begin_ += total;
    ++frames_ok_;
    return true;
  }
}

}  // namespace reckon::link
