#include "stats/csv.h"

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/input_file.h"

namespace reckon::stats {

Table parse_csv(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
      continue;
    }
    if (c == '"') quoted = true, any = true;
    else if (c == ',') record.push_back(field), field.clear(), any = true;
    else if (c == '\r') continue;
    else if (c == '\n') {
      if (any || !field.empty()) record.push_back(field), records.push_back(record);
      record.clear(), field.clear(), any = false;
    } else field += c, any = true;
  }
  if (quoted) throw InputError("data", source, "unterminated quoted field");
  if (any || !field.empty()) record.push_back(field), records.push_back(record);
  if (records.empty()) throw InputError("data", source, "empty file: no header row");

  Table t;
  t.source = source;
  t.columns = records.front();
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.columns.size())
      throw InputError(source + " row " + std::to_string(r + 1), std::to_string(records[r].size()) + " cells",
                       "header has " + std::to_string(t.columns.size()) + " columns");
    t.rows.push_back(std::move(records[r]));
  }
  return t;
}

Table read_csv(const std::string& path) {
  return parse_csv(read_input_file("data", path), path);
}

}  // namespace reckon::stats
