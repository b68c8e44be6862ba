#pragma once
// The JSON the link tools print (`reckon link listen|send|relay`): a decoded
// MAVLink message's fields, the parser's drops by cause, an emulator's
// statistics. Here, not in link (which uses only the standard library, for
// its fuzzer), so the input fuzzer can render hostile frames through it.
#include <nlohmann/json.hpp>

#include "link/frame.h"
#include "link/link_emulator.h"

namespace reckon::studies {

// Every field by name. Text is escaped to printable ASCII (escape_wire_text);
// a float that is NaN or infinite on the wire is null, and its name is
// listed in "non_finite" beside the fields: data from a datagram is reported,
// never printed as a number that is not one.
nlohmann::json message_fields_json(const link::Message& m);
nlohmann::json drops_json(const link::DropCounts& d);
nlohmann::json emulation_json(const link::EmulationStats& s);

}  // namespace reckon::studies
