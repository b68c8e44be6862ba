#include "link/messages.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/error.h"
#include "link/crc.h"

namespace reckon::link {
namespace {

using T = FieldType;

// Fields in XML order (common.xml / minimal.xml). The extension flag marks
// fields after <extensions/>.
std::vector<MessageDef> xml_table() {
  std::vector<MessageDef> t;
  t.push_back({0, "HEARTBEAT",
               {{"type", T::u8}, {"autopilot", T::u8}, {"base_mode", T::u8}, {"custom_mode", T::u32},
                {"system_status", T::u8}, {"mavlink_version", T::u8}}});
  t.push_back({30, "ATTITUDE",
               {{"time_boot_ms", T::u32}, {"roll", T::f32}, {"pitch", T::f32}, {"yaw", T::f32},
                {"rollspeed", T::f32}, {"pitchspeed", T::f32}, {"yawspeed", T::f32}}});
  t.push_back({69, "MANUAL_CONTROL",
               {{"target", T::u8}, {"x", T::i16}, {"y", T::i16}, {"z", T::i16}, {"r", T::i16},
                {"buttons", T::u16}, {"buttons2", T::u16, 1, true}, {"enabled_extensions", T::u8, 1, true},
                {"s", T::i16, 1, true}, {"t", T::i16, 1, true}, {"aux1", T::i16, 1, true},
                {"aux2", T::i16, 1, true}, {"aux3", T::i16, 1, true}, {"aux4", T::i16, 1, true},
                {"aux5", T::i16, 1, true}, {"aux6", T::i16, 1, true}}});
  // Clock synchronisation (tc1 = 0: a request; tc1 != 0: the answer, ts1
  // echoed), both in ns. Checked against the generated C header of common.xml
  // (c_library_v2 mavlink_msg_timesync.h): tc1 int64_t at offset 0, ts1
  // int64_t at 8, extensions target_system and target_component uint8_t at
  // 16 and 17, LEN 18, MIN_LEN 16, CRC 34; the mavlink-dialects crate's
  // Timesync {tc1: i64, ts1: i64, target_system: u8, target_component: u8};
  // node-mavlink 2.3.0's mavlink-mappings TimeSync (PAYLOAD_LENGTH 18,
  // MAGIC_NUMBER 34), which tests/link_node exchanges it with.
  t.push_back({111, "TIMESYNC",
               {{"tc1", T::i64}, {"ts1", T::i64}, {"target_system", T::u8, 1, true},
                {"target_component", T::u8, 1, true}}});
  // Carries angle of attack as name "AOA" (rad).
  t.push_back({251, "NAMED_VALUE_FLOAT", {{"time_boot_ms", T::u32}, {"name", T::chr, 10}, {"value", T::f32}}});
  return t;
}

// Wire order: base fields stably sorted by element size (largest first),
// extensions after them in XML order. CRC_EXTRA covers the base fields only.
MessageDef finalise(MessageDef d) {
  std::stable_partition(d.fields.begin(), d.fields.end(), [](const FieldDef& f) { return !f.extension; });
  auto base_end = std::find_if(d.fields.begin(), d.fields.end(), [](const FieldDef& f) { return f.extension; });
  std::stable_sort(d.fields.begin(), base_end,
                   [](const FieldDef& a, const FieldDef& b) { return type_size(a.type) > type_size(b.type); });
  std::uint16_t crc = crc_accumulate(std::string(d.name) + " ", kCrcInit);
  std::size_t offset = 0;
  for (auto& f : d.fields) {
    f.offset = static_cast<std::uint8_t>(offset);
    offset += type_size(f.type) * f.count;
    if (f.extension) continue;
    d.base_length = static_cast<std::uint8_t>(offset);
    crc = crc_accumulate(std::string(type_name(f.type)) + " " + std::string(f.name) + " ", crc);
    if (f.count > 1) crc = crc_accumulate(f.count, crc);
  }
  d.length = static_cast<std::uint8_t>(offset);
  d.crc_extra = static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
  return d;
}

const std::vector<MessageDef>& table() {
  static const std::vector<MessageDef> t = [] {
    std::vector<MessageDef> out;
    for (auto& d : xml_table()) out.push_back(finalise(d));
    return out;
  }();
  return t;
}

const FieldDef& require_field(const Message& m, std::string_view name) {
  const FieldDef* f = m.def->field(name);
  if (!f) throw InputError("field", std::string(name), "not a field of " + std::string(m.def->name));
  return *f;
}

std::uint64_t load_le(const std::uint8_t* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

void store_le(std::uint8_t* p, std::size_t n, std::uint64_t v) {
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// Integer range of a field type, for checking values before they are written.
void integer_range(FieldType t, double& lo, double& hi) {
  switch (t) {
    case T::u8: lo = 0; hi = 255; return;
    case T::i8: lo = -128; hi = 127; return;
    case T::u16: lo = 0; hi = 65535; return;
    case T::i16: lo = -32768; hi = 32767; return;
    case T::u32: lo = 0; hi = 4294967295.0; return;
    case T::i32: lo = -2147483648.0; hi = 2147483647.0; return;
    // 2^63 itself is a double but not an int64: set() checks value < -lo.
    case T::i64: lo = -9223372036854775808.0; hi = 9223372036854775808.0; return;
    default: lo = hi = 0; return;
  }
}

}  // namespace

std::string_view type_name(FieldType t) {
  switch (t) {
    case T::u8: return "uint8_t";
    case T::i8: return "int8_t";
    case T::u16: return "uint16_t";
    case T::i16: return "int16_t";
    case T::u32: return "uint32_t";
    case T::i32: return "int32_t";
    case T::i64: return "int64_t";
    case T::f32: return "float";
    case T::chr: return "char";
  }
  return "?";
}

std::size_t type_size(FieldType t) {
  switch (t) {
    case T::u8: case T::i8: case T::chr: return 1;
    case T::u16: case T::i16: return 2;
    case T::u32: case T::i32: case T::f32: return 4;
    case T::i64: return 8;
  }
  return 1;
}

const FieldDef* MessageDef::field(std::string_view field_name) const {
  for (const auto& f : fields)
    if (f.name == field_name) return &f;
  return nullptr;
}

const std::vector<MessageDef>& all_messages() { return table(); }

const MessageDef* find_message(std::uint32_t id) {
  for (const auto& d : table())
    if (d.id == id) return &d;
  return nullptr;
}

const MessageDef* find_message(std::string_view name) {
  for (const auto& d : table())
    if (d.name == name) return &d;
  return nullptr;
}

Message::Message(std::string_view name) : def(find_message(name)) {
  if (!def) {
    std::string known;
    for (const auto& d : table()) known += (known.empty() ? "" : ", ") + std::string(d.name);
    throw InputError("message", std::string(name), "unknown message (known: " + known + ")");
  }
}

double Message::read(const FieldDef& f) const {
  const std::uint8_t* p = payload.data() + f.offset;
  switch (f.type) {
    case T::u8: return p[0];
    case T::i8: return static_cast<std::int8_t>(p[0]);
    case T::u16: return static_cast<double>(load_le(p, 2));
    case T::i16: return static_cast<std::int16_t>(load_le(p, 2));
    case T::u32: return static_cast<double>(load_le(p, 4));
    case T::i32: return static_cast<std::int32_t>(load_le(p, 4));
    case T::i64: return static_cast<double>(static_cast<std::int64_t>(load_le(p, 8)));
    case T::f32: return std::bit_cast<float>(static_cast<std::uint32_t>(load_le(p, 4)));
    case T::chr: return p[0];
  }
  return 0.0;
}

void Message::write(const FieldDef& f, double value) {
  std::uint8_t* p = payload.data() + f.offset;
  switch (f.type) {
    case T::u8: case T::i8: case T::chr:
      p[0] = static_cast<std::uint8_t>(static_cast<std::int32_t>(value));
      return;
    case T::u16: case T::i16:
      store_le(p, 2, static_cast<std::uint32_t>(static_cast<std::int32_t>(value)));
      return;
    case T::u32: store_le(p, 4, static_cast<std::uint32_t>(value)); return;
    case T::i32: store_le(p, 4, static_cast<std::uint32_t>(static_cast<std::int32_t>(value))); return;
    case T::i64: store_le(p, 8, static_cast<std::uint64_t>(static_cast<std::int64_t>(value))); return;
    case T::f32: store_le(p, 4, std::bit_cast<std::uint32_t>(static_cast<float>(value))); return;
  }
}

std::int64_t Message::read_integer(const FieldDef& f) const {
  RECKON_DEMAND(f.type != T::f32 && f.type != T::chr, "read_integer on a non-integer field");
  const std::uint8_t* p = payload.data() + f.offset;
  switch (f.type) {
    case T::i8: return static_cast<std::int8_t>(p[0]);
    case T::i16: return static_cast<std::int16_t>(load_le(p, 2));
    case T::i32: return static_cast<std::int32_t>(load_le(p, 4));
    case T::i64: return static_cast<std::int64_t>(load_le(p, 8));
    default: return static_cast<std::int64_t>(load_le(p, type_size(f.type)));
  }
}

void Message::write_integer(const FieldDef& f, std::int64_t value) {
  RECKON_DEMAND(f.type != T::f32 && f.type != T::chr, "write_integer on a non-integer field");
  store_le(payload.data() + f.offset, type_size(f.type), static_cast<std::uint64_t>(value));
}

double Message::get(std::string_view field) const {
  const FieldDef& f = require_field(*this, field);
  if (f.type == T::chr) throw InputError("field", std::string(field), "is text, not a number");
  return read(f);
}

void Message::set(std::string_view field, double value) {
  const FieldDef& f = require_field(*this, field);
  const std::string fname(field);
  if (f.type == T::chr) throw InputError(fname, format_number(value), "is a text field");
  if (!std::isfinite(value)) throw InputError(fname, format_number(value), "must be finite");
  if (f.type == T::f32) {
    if (std::abs(value) > std::numeric_limits<float>::max())
      throw InputError(fname, format_number(value), "does not fit a float");
  } else {
    double lo, hi;
    integer_range(f.type, lo, hi);
    if (value != std::floor(value) || value < lo || value > hi || (f.type == T::i64 && value >= hi))
      throw InputError(fname, format_number(value),
                       "must be an integer in [" + format_number(lo) + ", " + format_number(hi) + "] (" +
                           std::string(type_name(f.type)) + ")");
  }
  write(f, value);
}

std::string Message::get_text(std::string_view field) const {
  const FieldDef& f = require_field(*this, field);
  if (f.type != T::chr) throw InputError("field", std::string(field), "is a number, not text");
  const char* p = reinterpret_cast<const char*>(payload.data() + f.offset);
  return std::string(p, strnlen(p, f.count));
}

std::string escape_wire_text(std::string_view bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size());
  for (const char c : bytes) {
    const auto b = static_cast<unsigned char>(c);
    if (b == '\\') {
      out += "\\\\";
    } else if (b >= 0x20 && b < 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[b >> 4];
      out += kHex[b & 15];
    }
  }
  return out;
}

void Message::set_text(std::string_view field, std::string_view text) {
  const FieldDef& f = require_field(*this, field);
  if (f.type != T::chr) throw InputError(std::string(field), std::string(text), "is a number field");
  if (text.size() > f.count)
    throw InputError(std::string(field), std::string(text),
                     "longer than " + std::to_string(f.count) + " characters");
  std::memset(payload.data() + f.offset, 0, f.count);
  std::memcpy(payload.data() + f.offset, text.data(), text.size());
}

void apply_assignments(Message& m, std::string_view assignments) {
  std::size_t start = 0;
  while (start <= assignments.size()) {
    std::size_t comma = assignments.find(',', start);
    if (comma == std::string_view::npos) comma = assignments.size();
    std::string_view item = assignments.substr(start, comma - start);
    std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw InputError("--set", "'" + std::string(item) + "'", "expected FIELD=VALUE");
    std::string_view name = item.substr(0, eq), value = item.substr(eq + 1);
    const FieldDef& f = require_field(m, name);
    if (f.type == T::chr) {
      m.set_text(name, value);
    } else {
      std::string v(value);
      char* end = nullptr;
      double x = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size())
        throw InputError(std::string(name), "'" + v + "'", "not a number");
      m.set(name, x);
    }
    start = comma + 1;
  }
}

}  // namespace reckon::link
