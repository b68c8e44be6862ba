// JSON export: one document,
//   {"format": "reckon-session-export", "schema_version": 2, "what": "passes",
//    "tables": {"pass": {"units": {"rmste_deg": "deg", ...},
//                        "columns": {"rmste_deg": [2.2455, ...], ...}}, ...}}
// column-oriented like the .mat file; a NULL is null. nlohmann_json prints
// doubles in their shortest round-trip form, so they read back exactly.
#include <nlohmann/json.hpp>

#include "record/export_table.h"

namespace reckon::record::exporting {

void write_json(const std::vector<Table>& tables, ExportWhat what, int schema_version, const std::string& path) {
  using Json = nlohmann::ordered_json;
  Json doc;
  doc["format"] = "reckon-session-export";
  doc["schema_version"] = schema_version;
  doc["what"] = std::string(to_string(what));
  Json& all = doc["tables"] = Json::object();
  for (const auto& t : tables) {
    Json units = Json::object(), columns = Json::object();
    for (const auto& c : t.columns) {
      units[c.name] = c.unit;
      Json v = Json::array();
      switch (c.type) {
        case ColumnType::real:
          for (const auto& x : c.reals) v.push_back(x ? Json(*x) : Json(nullptr));
          break;
        case ColumnType::integer:
          for (const auto& x : c.integers) v.push_back(x ? Json(*x) : Json(nullptr));
          break;
        case ColumnType::text:
          for (const auto& x : c.texts) v.push_back(x);
          break;
      }
      columns[c.name] = std::move(v);
    }
    all[t.name] = Json{{"units", std::move(units)}, {"columns", std::move(columns)}};
  }
  std::ofstream out = open_for_writing(path);
  // Invalid UTF-8 in a comment is replaced (U+FFFD), not a failed export.
  out << doc.dump(1, ' ', false, Json::error_handler_t::replace) << '\n';
  finish_writing(out, path);
}

}  // namespace reckon::record::exporting
