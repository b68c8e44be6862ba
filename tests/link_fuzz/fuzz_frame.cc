// Fuzz target: arbitrary bytes into the MAVLink frame parser, as one datagram
// and as a stream split at an input-chosen point. Every decoded message must
// re-encode to a frame that decodes to the same header and payload; ASan and
// UBSan catch out-of-bounds reads and undefined behaviour.
#include <cstdint>
#include <cstring>
#include <span>

#include "link/frame.h"

using namespace reckon::link;

namespace {

void require(bool ok) {
  if (!ok) __builtin_trap();
}

void roundtrip(const Message& m) {
  // Read every field of every decoded message: the check here is ASan/UBSan
  // (an out-of-bounds or misaligned read traps); the byte comparison below
  // checks the values.
  for (const auto& f : m.def->fields) (void)m.read(f);
  FrameParser p;
  p.feed_datagram(encode_frame(m));
  Message back(*m.def);
  require(p.next(back));
  require(back.def == m.def && back.seq == m.seq && back.sysid == m.sysid && back.compid == m.compid);
  require(std::memcmp(back.payload.data(), m.payload.data(), m.def->length) == 0);
  require(!p.next(back));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  Message m(*find_message(0u));

  FrameParser datagram;
  datagram.feed_datagram(bytes);
  std::uint64_t n_datagram = 0;
  while (datagram.next(m)) {
    roundtrip(m);
    ++n_datagram;
  }

  // The same bytes as a stream in two pieces: at least as many frames are found
  // once the stream is complete (a datagram end can only cut frames short).
  FrameParser stream;
  const std::size_t cut = size ? data[0] % (size + 1) : 0;
  std::uint64_t n_stream = 0;
  stream.feed(bytes.subspan(0, cut));
  while (stream.next(m)) ++n_stream;
  stream.feed_datagram(bytes.subspan(cut));
  while (stream.next(m)) ++n_stream;
  require(n_stream == n_datagram);
  return 0;
}
