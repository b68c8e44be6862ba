#include "stats/table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "common/error.h"
#include "common/number.h"
#include "stats/csv.h"
#include "stats/sqlite_table.h"

namespace reckon::stats {

namespace {
constexpr double kMaxStatisticValue = 1e100;
}  // namespace

bool Table::has_column(const std::string& name) const {
  for (const auto& c : columns)
    if (c == name) return true;
  return false;
}

std::size_t Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  std::string known;
  for (const auto& c : columns) known += (known.empty() ? "" : ",") + c;
  throw InputError("column", "'" + name + "'", "not in " + source + " (columns: " + known + ")");
}

std::optional<double> Table::number(std::size_t row, std::size_t col) const {
  const std::string& cell = rows[row][col];
  std::size_t b = cell.find_first_not_of(" \t");
  if (b == std::string::npos) return std::nullopt;
  std::size_t e = cell.find_last_not_of(" \t");
  std::string s = cell.substr(b, e - b + 1);
  const auto v = to_finite_number(s);
  if (!v)
    throw InputError(source + " row " + std::to_string(row + 2) + " column " + columns[col], "'" + cell + "'",
                     "not a finite number");
  // Sums of squares of the values (variances, chi-square) must stay finite:
  // a rating, an error or a delay is nowhere near this bound.
  if (std::fabs(*v) > kMaxStatisticValue)
    throw InputError(source + " row " + std::to_string(row + 2) + " column " + columns[col], "'" + cell + "'",
                     "is beyond +/-1e100, where sums of squares overflow");
  return *v;
}

Table read_table(const std::string& path, const std::string& sqlite_table) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("data", path, "cannot open file");
  char magic[16] = {};
  in.read(magic, 16);
  if (in.gcount() == 16 && std::string(magic, 15) == "SQLite format 3") return read_sqlite_table(path, sqlite_table);
  return read_csv(path);
}

}  // namespace reckon::stats
