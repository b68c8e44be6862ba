#include "studies/link_json.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace reckon::studies {

using nlohmann::json;

json message_fields_json(const link::Message& m) {
  json f = json::object();
  json non_finite = json::array();
  for (const auto& fd : m.def->fields) {
    const std::string name(fd.name);
    if (fd.type == link::FieldType::chr) {
      f[name] = link::escape_wire_text(m.get_text(fd.name));
    } else if (fd.type == link::FieldType::f32) {
      const double v = m.read(fd);
      if (std::isfinite(v)) {
        f[name] = v;
      } else {
        f[name] = nullptr;
        non_finite.push_back(name);
      }
    } else {
      f[name] = static_cast<std::int64_t>(m.read(fd));
    }
  }
  if (!non_finite.empty()) f["non_finite"] = non_finite;
  return f;
}

json drops_json(const link::DropCounts& d) {
  return {{"bad_crc", d.bad_crc},      {"truncated", d.truncated}, {"unknown_id", d.unknown_id},
          {"signed", d.signed_frames}, {"bad_flags", d.bad_flags}, {"garbage_bytes", d.garbage_bytes}};
}

json emulation_json(const link::EmulationStats& s) {
  return {{"pushed", s.pushed},         {"delivered", s.delivered}, {"lost", s.lost},
          {"duplicated", s.duplicated}, {"reordered", s.reordered}, {"overflowed", s.overflowed}};
}

}  // namespace reckon::studies
