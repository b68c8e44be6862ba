#pragma once
// The MAVLink messages reckon speaks, as one table (messages.cc), and a
// decoded message: a zero-filled payload read and written through that table.
// Field order on the wire, offsets, lengths and CRC_EXTRA are all derived from
// the table in XML order, exactly as the MAVLink generator does.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace reckon::link {

inline constexpr std::size_t kMaxPayload = 255;

enum class FieldType : std::uint8_t { u8, i8, u16, i16, u32, i32, i64, f32, chr };

std::string_view type_name(FieldType t);  // "uint8_t", "float", "char", ...
std::size_t type_size(FieldType t);

struct FieldDef {
  std::string_view name;
  FieldType type;
  std::uint8_t count = 1;   // > 1 for arrays (only char arrays are used)
  bool extension = false;   // MAVLink 2 extension: not reordered, not in CRC_EXTRA
  std::uint8_t offset = 0;  // filled in from the wire order
};

struct MessageDef {
  std::uint32_t id;
  std::string_view name;
  std::vector<FieldDef> fields;  // wire order
  std::uint8_t base_length = 0;  // payload length without extensions
  std::uint8_t length = 0;       // payload length with extensions
  std::uint8_t crc_extra = 0;
  const FieldDef* field(std::string_view field_name) const;  // nullptr if absent
};

// nullptr when the message is not in the table.
const MessageDef* find_message(std::uint32_t id);
const MessageDef* find_message(std::string_view name);
const std::vector<MessageDef>& all_messages();

// One message with its header fields; payload bytes past the received length
// are zero, as MAVLink 2 truncation requires.
struct Message {
  explicit Message(const MessageDef& d) : def(&d) {}
  // Throws InputError for a message name that is not in the table.
  explicit Message(std::string_view name);

  const MessageDef* def;
  std::uint8_t seq = 0;
  std::uint8_t sysid = 0;
  std::uint8_t compid = 0;
  std::array<std::uint8_t, kMaxPayload> payload{};

  // Numeric fields. get/set throw InputError naming the field for an unknown
  // name, a char field, or (set) a value the field type cannot hold exactly.
  double get(std::string_view field) const;
  void set(std::string_view field, double value);
  // char[] fields (NUL-padded on the wire). get_text gives the bytes as
  // received: anything a sender put there, not necessarily text.
  std::string get_text(std::string_view field) const;
  void set_text(std::string_view field, std::string_view text);

  // Fast typed access by field definition (no name lookup, no checks).
  // Through a double, an int64 field is exact only up to 2^53 (104 days of
  // nanoseconds); read_integer/write_integer carry every int64 exactly.
  double read(const FieldDef& f) const;
  void write(const FieldDef& f, double value);
  std::int64_t read_integer(const FieldDef& f) const;  // integer fields only
  void write_integer(const FieldDef& f, std::int64_t value);
};

// Bytes from the wire made safe to print or put in JSON: printable ASCII
// stays (a backslash doubled), every other byte becomes \xNN. MAVLink's
// char fields are ASCII; a datagram from any host may hold anything, and a
// JSON writer refuses bytes that are not UTF-8 (issue 16, class 8).
std::string escape_wire_text(std::string_view bytes);

// "FIELD=VALUE,FIELD=VALUE" applied to m; char fields take text, the rest
// numbers. Throws InputError naming the field.
void apply_assignments(Message& m, std::string_view assignments);

}  // namespace reckon::link
