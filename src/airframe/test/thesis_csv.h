#pragma once
// Reads the verified thesis tables in data/thesis (RECKON_THESIS_DATA_DIR):
// comma-separated, one header row, double-quoted fields may hold commas.
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace reckon::airframe::test {

using CsvRow = std::map<std::string, std::string>;

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) { out.push_back(cell); cell.clear(); }
    else if (c != '\r') cell += c;
  }
  out.push_back(cell);
  return out;
}

inline std::vector<CsvRow> read_thesis_csv(const std::string& file) {
  const std::string path = std::string(RECKON_THESIS_DATA_DIR) + "/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split_csv_line(line);
    CsvRow row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// name -> value of a (name,value,...) parameter file.
inline std::map<std::string, double> read_parameters(const std::string& file) {
  std::map<std::string, double> out;
  for (const auto& r : read_thesis_csv(file))
    if (!r.at("value").empty()) out[r.at("name")] = std::stod(r.at("value"));
  return out;
}

// Number of decimals printed in a table cell ("0.407" -> 3, "11.20" -> 2).
inline int printed_decimals(const std::string& cell) {
  const auto dot = cell.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(cell.size() - dot - 1);
}

}  // namespace reckon::airframe::test
