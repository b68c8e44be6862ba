// MAVLink codec against criteria.md section 8 (CRC check value, CRC_EXTRA,
// the four test vectors) and the parser's drop accounting.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "link/crc.h"
#include "link/frame.h"
#include "link/typed_messages.h"

using namespace reckon::link;
using Bytes = std::vector<std::uint8_t>;

namespace {

Bytes hex(const std::string& text) {
  std::istringstream in(text);
  Bytes out;
  unsigned v;
  while (in >> std::hex >> v) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

const Bytes kHeartbeat = hex("fd 09 00 00 00 ff be 00 00 00 00 00 00 00 06 08 00 04 03 3d 48");
const Bytes kManual = hex("fd 0b 00 00 01 ff be 45 00 00 f4 01 00 00 f4 01 00 00 00 00 01 6d dc");
const Bytes kManualTruncated = hex("fd 02 00 00 02 ff be 45 00 00 06 ff 64 d8");
const Bytes kAttitude = hex("fd 0c 00 00 07 01 01 1e 00 00 40 e2 01 00 00 00 00 00 cd cc cc 3d f2 be");

Message with_header(Message m, int seq, int sys, int comp) {
  m.seq = static_cast<std::uint8_t>(seq);
  m.sysid = static_cast<std::uint8_t>(sys);
  m.compid = static_cast<std::uint8_t>(comp);
  return m;
}

std::vector<Message> parse_all(FrameParser& p, const Bytes& bytes, bool datagram = true) {
  if (datagram) p.feed_datagram(bytes);
  else p.feed(bytes);
  std::vector<Message> out;
  Message m(*find_message(0u));
  while (p.next(m)) out.push_back(m);
  return out;
}

}  // namespace

TEST(Crc, CheckValueOf123456789) { EXPECT_EQ(crc_accumulate(std::string_view("123456789"), kCrcInit), 0x6F91); }

TEST(Messages, CrcExtraAndLengthsFromTheTable) {
  EXPECT_EQ(find_message("HEARTBEAT")->crc_extra, 50);
  EXPECT_EQ(find_message("ATTITUDE")->crc_extra, 39);
  EXPECT_EQ(find_message("MANUAL_CONTROL")->crc_extra, 243);
  EXPECT_EQ(find_message("NAMED_VALUE_FLOAT")->crc_extra, 170);  // node-mavlink's MAGIC_NUMBER
  EXPECT_EQ(find_message(0u)->length, 9);
  EXPECT_EQ(find_message(30u)->length, 28);
  EXPECT_EQ(find_message(69u)->base_length, 11);
  EXPECT_EQ(find_message(69u)->length, 30);
  EXPECT_EQ(find_message(251u)->length, 18);
}

TEST(Messages, WireOrderOffsets) {
  const MessageDef& mc = *find_message("MANUAL_CONTROL");
  EXPECT_EQ(mc.field("x")->offset, 0);
  EXPECT_EQ(mc.field("buttons")->offset, 8);
  EXPECT_EQ(mc.field("target")->offset, 10);
  EXPECT_EQ(mc.field("buttons2")->offset, 11);
  EXPECT_EQ(mc.field("enabled_extensions")->offset, 13);
  EXPECT_EQ(mc.field("s")->offset, 14);
  EXPECT_EQ(mc.field("aux6")->offset, 28);
  const MessageDef& hb = *find_message("HEARTBEAT");
  EXPECT_EQ(hb.field("custom_mode")->offset, 0);
  EXPECT_EQ(hb.field("mavlink_version")->offset, 8);
  const MessageDef& nv = *find_message("NAMED_VALUE_FLOAT");
  EXPECT_EQ(nv.field("value")->offset, 4);
  EXPECT_EQ(nv.field("name")->offset, 8);
}

TEST(Encode, TestVectors) {
  Heartbeat hb;  // GCS, invalid autopilot, active, version 3
  EXPECT_EQ(encode_frame(with_header(to_message(hb), 0, 255, 190)), kHeartbeat);
  ManualControl mc;
  mc.x = 500;
  mc.z = 500;
  mc.target = 1;
  EXPECT_EQ(encode_frame(with_header(to_message(mc), 1, 255, 190)), kManual);
  ManualControl mt;
  mt.x = -250;
  EXPECT_EQ(encode_frame(with_header(to_message(mt), 2, 255, 190)), kManualTruncated);
  Attitude at;
  at.time_boot_ms = 123456;
  at.pitch = 0.1f;
  EXPECT_EQ(encode_frame(with_header(to_message(at), 7, 1, 1)), kAttitude);
}

TEST(Encode, AllZeroPayloadKeepsFirstByte) {
  Message m("MANUAL_CONTROL");
  EXPECT_EQ(encode_frame(m).size(), 13u);  // 12 + 1 payload byte
  EXPECT_EQ(encode_frame(m)[1], 1);
}

TEST(Decode, TestVectors) {
  FrameParser p;
  auto a = parse_all(p, kAttitude);
  ASSERT_EQ(a.size(), 1u);
  const Attitude at = to_attitude(a[0]);
  EXPECT_EQ(at.time_boot_ms, 123456u);
  EXPECT_EQ(at.pitch, 0.1f);
  EXPECT_EQ(at.yaw, 0.0f);  // zero-filled after truncation
  EXPECT_EQ(at.pitchspeed, 0.0f);
  EXPECT_EQ(a[0].seq, 7);
  EXPECT_EQ(a[0].sysid, 1);

  auto m = parse_all(p, kManualTruncated);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(to_manual_control(m[0]).x, -250);
  EXPECT_EQ(to_manual_control(m[0]).target, 0);
  EXPECT_EQ(m[0].get("aux6"), 0.0);

  auto h = parse_all(p, kHeartbeat);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(to_heartbeat(h[0]).type, 6);
  EXPECT_EQ(to_heartbeat(h[0]).autopilot, 8);
  EXPECT_EQ(to_heartbeat(h[0]).system_status, 4);
  EXPECT_EQ(to_heartbeat(h[0]).mavlink_version, 3);
  EXPECT_EQ(h[0].compid, 190);
  EXPECT_EQ(p.frames_ok(), 3u);
  EXPECT_EQ(p.dropped().bad_crc + p.dropped().truncated + p.dropped().garbage_bytes, 0u);
}

TEST(Decode, UntruncatedPayloadAccepted) {
  // The same ATTITUDE sent with all 28 bytes (a sender that does not truncate).
  Bytes full = {0xfd, 28, 0, 0, 7, 1, 1, 0x1e, 0, 0, 0x40, 0xe2, 0x01, 0, 0, 0, 0, 0, 0xcd, 0xcc, 0xcc, 0x3d};
  full.resize(10 + 28, 0);
  std::uint16_t crc = crc_accumulate(full.data() + 1, full.size() - 1, kCrcInit);
  crc = crc_accumulate(std::uint8_t{39}, crc);
  full.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  full.push_back(static_cast<std::uint8_t>(crc >> 8));
  FrameParser p;
  auto a = parse_all(p, full);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(to_attitude(a[0]).pitch, 0.1f);
}

TEST(Decode, NamedValueFloatCarriesAngleOfAttack) {
  NamedValueFloat v{4321, kAngleOfAttackName, 0.0625f};
  FrameParser p;
  auto m = parse_all(p, encode_frame(to_message(v)));
  ASSERT_EQ(m.size(), 1u);
  const auto back = to_named_value_float(m[0]);
  EXPECT_EQ(back.name, "AOA");
  EXPECT_EQ(back.value, 0.0625f);
  EXPECT_EQ(back.time_boot_ms, 4321u);
  EXPECT_THROW(to_message(NamedValueFloat{0, "ELEVENCHARS", 0}), reckon::InputError);
}

TEST(Decode, ResynchronisesThroughGarbageAndCountsDrops) {
  Bytes bad_crc = kManual;
  bad_crc[12] ^= 0x40;  // flip a payload bit
  Bytes unknown = hex("fd 01 00 00 00 01 01 99 99 00 00 12 34");  // msgid 0x009999
  Bytes signed_frame = kHeartbeat;
  signed_frame[2] = kFlagSigned;
  {  // recompute the CRC over the changed flags byte, then append a signature
    signed_frame.resize(signed_frame.size() - 2);
    std::uint16_t crc = crc_accumulate(signed_frame.data() + 1, signed_frame.size() - 1, kCrcInit);
    crc = crc_accumulate(std::uint8_t{50}, crc);
    signed_frame.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    signed_frame.push_back(static_cast<std::uint8_t>(crc >> 8));
    signed_frame.insert(signed_frame.end(), 13, 0xAB);
  }
  Bytes stream = {0x00, 0x11, 0xfd, 0x22};  // garbage with a stray magic byte
  for (const Bytes* b : std::initializer_list<const Bytes*>{&kHeartbeat, &bad_crc, &unknown, &kAttitude, &signed_frame, &kManualTruncated})
    stream.insert(stream.end(), b->begin(), b->end());
  stream.insert(stream.end(), kAttitude.begin(), kAttitude.begin() + 15);  // cut off

  FrameParser p;
  auto got = parse_all(p, stream);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].def->name, "HEARTBEAT");
  EXPECT_EQ(got[1].def->name, "ATTITUDE");
  EXPECT_EQ(got[2].def->name, "MANUAL_CONTROL");
  EXPECT_EQ(to_manual_control(got[2]).x, -250);
  EXPECT_EQ(p.dropped().bad_crc, 1u);    // the flipped frame
  EXPECT_EQ(p.dropped().bad_flags, 1u);  // the stray magic: its "flags" byte is 0xfd
  // 2 + 1 around the stray magic, 22 after the bad frame's magic, 14 after the cut one's.
  EXPECT_EQ(p.dropped().garbage_bytes, 39u);
  EXPECT_EQ(p.dropped().unknown_id, 1u);
  EXPECT_EQ(p.dropped().signed_frames, 1u);
  EXPECT_GE(p.dropped().truncated, 1u);
}

TEST(Decode, StreamSplitAnywhereGivesTheSameMessages) {
  Bytes stream;
  for (const Bytes* b : {&kHeartbeat, &kManual, &kAttitude, &kManualTruncated})
    stream.insert(stream.end(), b->begin(), b->end());
  for (std::size_t chunk = 1; chunk <= stream.size(); ++chunk) {
    FrameParser p;
    std::vector<Message> got;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      Bytes piece(stream.begin() + static_cast<std::ptrdiff_t>(i),
                  stream.begin() + static_cast<std::ptrdiff_t>(std::min(stream.size(), i + chunk)));
      auto g = parse_all(p, piece, false);
      got.insert(got.end(), g.begin(), g.end());
    }
    ASSERT_EQ(got.size(), 4u) << "chunk " << chunk;
    EXPECT_EQ(to_attitude(got[2]).pitch, 0.1f);
    EXPECT_EQ(p.dropped().bad_crc + p.dropped().garbage_bytes, 0u);
  }
}

// A char field from any host may hold any bytes (issue 16): they arrive as
// sent, and escape_wire_text makes them printable ASCII that any JSON
// writer takes.
TEST(Messages, WireTextOfAnyBytesIsEscapedToPrintableAscii) {
  Message m("NAMED_VALUE_FLOAT");
  const std::string raw("A\xff\\\x01\x7f\"z", 7);
  m.set_text("name", raw);
  FrameParser p;
  const auto got = parse_all(p, encode_frame(with_header(m, 3, 1, 1)));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].get_text("name"), raw);
  EXPECT_EQ(escape_wire_text(raw), "A\\xff\\\\\\x01\\x7f\"z");
  EXPECT_EQ(escape_wire_text("AOA"), "AOA");
  for (int b = 0; b < 256; ++b) {
    const std::string e = escape_wire_text(std::string(1, static_cast<char>(b)));
    for (char c : e) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "byte " << b;
  }
}

TEST(Messages, SetRejectsValuesTheFieldCannotHold) {
  Message m("MANUAL_CONTROL");
  EXPECT_THROW(m.set("x", 40000), reckon::InputError);
  EXPECT_THROW(m.set("x", 1.5), reckon::InputError);
  EXPECT_THROW(m.set("target", -1), reckon::InputError);
  EXPECT_THROW(m.set("nope", 1), reckon::InputError);
  EXPECT_THROW(Message("NOT_A_MESSAGE"), reckon::InputError);
  try {
    apply_assignments(m, "x=500,y=abc");
    FAIL();
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "y");
    EXPECT_NE(std::string(e.what()).find("abc"), std::string::npos);
  }
  apply_assignments(m, "x=-1000,z=500,target=1");
  EXPECT_EQ(m.get("x"), -1000);
  EXPECT_EQ(m.get("z"), 500);
}

TEST(Decode, FakeHeaderWithUnknownIdDoesNotSwallowTheNextFrame) {
  // A stray magic whose "header" reads as an unknown message of length 5:
  // skipping 17 bytes whole would eat the heartbeat that follows.
  Bytes stream = {0xfd, 0x05, 0x00};
  stream.insert(stream.end(), kHeartbeat.begin(), kHeartbeat.end());
  FrameParser p;
  auto got = parse_all(p, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].def->name, "HEARTBEAT");
  EXPECT_EQ(p.dropped().unknown_id, 1u);
}

// ---- TIMESYNC (111) against an independent encoder -------------------------
// timesync_frame.py builds the frame from the specification with its own
// CRC-16/MCRF4XX (bitwise) and its own struct packing; it also asserts the
// published CRC_EXTRA 34 (c_library_v2 mavlink_msg_timesync.h).

namespace {

Bytes python_timesync_frame(int seq, int sys, int comp, const TimeSync& t) {
  const std::string cmd = std::string(RECKON_PYTHON) + " " + RECKON_TIMESYNC_SCRIPT + " " + std::to_string(seq) +
                          " " + std::to_string(sys) + " " + std::to_string(comp) + " " + std::to_string(t.tc1) +
                          " " + std::to_string(t.ts1) + " " + std::to_string(t.target_system) + " " +
                          std::to_string(t.target_component);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  if (pclose(p) != 0) return {};
  return hex(out);
}

}  // namespace

TEST(TimeSync, TableEntryMatchesThePublishedDefinition) {
  const MessageDef& d = *find_message(111u);
  EXPECT_EQ(d.name, "TIMESYNC");
  EXPECT_EQ(d.crc_extra, 34);  // MAVLINK_MSG_ID_TIMESYNC_CRC
  EXPECT_EQ(d.base_length, 16);  // MAVLINK_MSG_ID_TIMESYNC_MIN_LEN
  EXPECT_EQ(d.length, 18);       // MAVLINK_MSG_ID_TIMESYNC_LEN
  EXPECT_EQ(d.field("tc1")->offset, 0);
  EXPECT_EQ(d.field("ts1")->offset, 8);
  EXPECT_EQ(d.field("target_system")->offset, 16);
  EXPECT_EQ(d.field("target_component")->offset, 17);
  EXPECT_TRUE(d.field("target_system")->extension);
  EXPECT_EQ(type_name(d.field("tc1")->type), "int64_t");
}

TEST(TimeSync, EncodesAsTheIndependentEncoderDoes) {
  // Full payload: tc1 beyond 2^53 (an epoch-ns clock) must survive exactly;
  // a negative ts1 exercises the sign.
  const TimeSync reply{1234567890123456789, -987654321012345678, 255, 190};
  const Bytes want = python_timesync_frame(7, 1, 1, reply);
  ASSERT_EQ(want.size(), 12u + 18u) << "timesync_frame.py failed";
  EXPECT_EQ(encode_frame(with_header(to_message(reply), 7, 1, 1)), want);
  FrameParser p;
  auto m = parse_all(p, want);
  ASSERT_EQ(m.size(), 1u);
  const TimeSync back = to_timesync(m[0]);
  EXPECT_EQ(back.tc1, reply.tc1);
  EXPECT_EQ(back.ts1, reply.ts1);
  EXPECT_EQ(back.target_system, 255);
  EXPECT_EQ(back.target_component, 190);
}

TEST(TimeSync, ZeroExtensionsAndHighBytesAreTruncatedAndZeroFilled) {
  // A broadcast request: tc1 = 0, targets 0, ts1 < 2^32, so the payload's
  // last 6 bytes are zero and go: 12 bytes are sent (8 of tc1 + 4 of ts1).
  const TimeSync request{0, 123456789, 0, 0};
  const Bytes want = python_timesync_frame(0, 255, 190, request);
  ASSERT_EQ(want.size(), 12u + 12u) << "timesync_frame.py failed";
  EXPECT_EQ(want[1], 12);
  const Bytes got = encode_frame(with_header(to_message(request), 0, 255, 190));
  EXPECT_EQ(got, want);
  FrameParser p;
  // A stale payload in the decode target must not leak into the zero-filled tail.
  Message stale = to_message(TimeSync{-1, -1, 9, 9});
  p.feed_datagram(got);
  ASSERT_TRUE(p.next(stale));
  const TimeSync back = to_timesync(stale);
  EXPECT_EQ(back.tc1, 0);
  EXPECT_EQ(back.ts1, 123456789);
  EXPECT_EQ(back.target_system, 0);
  EXPECT_EQ(back.target_component, 0);
  // Without extensions (16 bytes, as a pre-extension sender sends it).
  const TimeSync base_only{5, -6, 0, 0};
  const Bytes base_frame = python_timesync_frame(1, 1, 1, base_only);
  ASSERT_EQ(base_frame.size(), 12u + 16u);
  EXPECT_EQ(encode_frame(with_header(to_message(base_only), 1, 1, 1)), base_frame);
  auto m = parse_all(p, base_frame);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(to_timesync(m[0]).tc1, 5);
  EXPECT_EQ(to_timesync(m[0]).ts1, -6);
  EXPECT_EQ(to_timesync(m[0]).target_system, 0);
}

TEST(TimeSync, Int64FieldsThroughTheNumericInterface) {
  Message m("TIMESYNC");
  m.set("tc1", -9223372036854775808.0);  // -2^63: representable
  EXPECT_EQ(to_timesync(m).tc1, std::numeric_limits<std::int64_t>::min());
  EXPECT_THROW(m.set("tc1", 9223372036854775808.0), reckon::InputError);  // 2^63: not an int64
  EXPECT_THROW(m.set("ts1", 0.5), reckon::InputError);
  m.set("ts1", 4503599627370496.0);  // 2^52
  EXPECT_EQ(m.get("ts1"), 4503599627370496.0);
  EXPECT_THROW(to_timesync(Message("HEARTBEAT")), reckon::InputError);
}
