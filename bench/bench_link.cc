// MAVLink codec throughput: encode and decode of the station's hot messages,
// and the parser on a datagram of mixed frames and garbage.
#include <benchmark/benchmark.h>

#include <vector>

#include "link/frame.h"
#include "link/typed_messages.h"

using namespace reckon::link;

namespace {

Attitude sample_attitude() {
  Attitude a;
  a.time_boot_ms = 123456;
  a.roll = 0.01f;
  a.pitch = 0.1f;
  a.yaw = 1.0f;
  a.rollspeed = 0.001f;
  a.pitchspeed = -0.2f;
  a.yawspeed = 0.003f;
  return a;
}

void BM_EncodeAttitudeStruct(benchmark::State& st) {
  // Struct -> table-driven Message (field lookup by name) -> frame.
  const Attitude a = sample_attitude();
  std::array<std::uint8_t, kMaxFrame> buf;
  for (auto _ : st) {
    Message m = to_message(a);
    benchmark::DoNotOptimize(encode_frame(m, std::span<std::uint8_t, kMaxFrame>(buf)));
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_EncodeAttitudeFrame(benchmark::State& st) {
  // Framing alone: truncation, header, CRC over 38 bytes.
  const Message m = to_message(sample_attitude());
  std::array<std::uint8_t, kMaxFrame> buf;
  for (auto _ : st) benchmark::DoNotOptimize(encode_frame(m, std::span<std::uint8_t, kMaxFrame>(buf)));
  st.SetItemsProcessed(st.iterations());
}

void BM_DecodeAttitudeDatagram(benchmark::State& st) {
  const std::vector<std::uint8_t> frame = encode_frame(to_message(sample_attitude()));
  FrameParser p;
  Message m(*find_message(30u));
  for (auto _ : st) {
    p.feed_datagram(frame);
    while (p.next(m)) benchmark::DoNotOptimize(m.payload[0]);
  }
  st.SetItemsProcessed(st.iterations());
  st.SetBytesProcessed(st.iterations() * static_cast<std::int64_t>(frame.size()));
}

void BM_DecodeAttitudeToStruct(benchmark::State& st) {
  const std::vector<std::uint8_t> frame = encode_frame(to_message(sample_attitude()));
  FrameParser p;
  Message m(*find_message(30u));
  for (auto _ : st) {
    p.feed_datagram(frame);
    while (p.next(m)) benchmark::DoNotOptimize(to_attitude(m).pitch);
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_ParseMixedStream(benchmark::State& st) {
  // 100 frames (ATTITUDE, AOA, MANUAL_CONTROL, HEARTBEAT) with 8 garbage
  // bytes before every fourth one, fed as one buffer.
  std::vector<std::uint8_t> stream;
  const Message msgs[] = {to_message(sample_attitude()), to_message(NamedValueFloat{1, "AOA", 0.05f}),
                          to_message(ManualControl{500, 0, 500, 0, 0, 1}), to_message(Heartbeat{})};
  for (int i = 0; i < 100; ++i) {
    if (i % 4 == 0) stream.insert(stream.end(), {0x00, 0x13, 0x37, 0x42, 0x99, 0x01, 0xaa, 0x55});
    const auto f = encode_frame(msgs[i % 4]);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  FrameParser p;
  Message m(*find_message(0u));
  for (auto _ : st) {
    p.feed_datagram(stream);
    int n = 0;
    while (p.next(m)) ++n;
    benchmark::DoNotOptimize(n);
  }
  st.SetItemsProcessed(st.iterations() * 100);
  st.SetBytesProcessed(st.iterations() * static_cast<std::int64_t>(stream.size()));
}

}  // namespace

BENCHMARK(BM_EncodeAttitudeStruct);
BENCHMARK(BM_EncodeAttitudeFrame);
BENCHMARK(BM_DecodeAttitudeDatagram);
BENCHMARK(BM_DecodeAttitudeToStruct);
BENCHMARK(BM_ParseMixedStream);
BENCHMARK_MAIN();
