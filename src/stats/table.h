#pragma once
// A table of text cells with named columns, read from a CSV file or a session
// database. Cells stay text until a statistic asks for a number, so an error
// can name the file, row and column of the cell that is not a number.
#include <optional>
#include <string>
#include <vector>

namespace reckon::stats {

struct Table {
  std::string source;                         // file name, for error messages
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // every row has columns.size() cells

  // Index of `name`; throws InputError naming the source and the known columns.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  // The cell as a number: nullopt for an empty cell (the thesis has no value
  // there); throws InputError for text that is not a finite number.
  std::optional<double> number(std::size_t row, std::size_t col) const;
  const std::string& text(std::size_t row, std::size_t col) const { return rows[row][col]; }
};

// CSV or SQLite, chosen by the file's first bytes. `sqlite_table` names the
// table to read from a database (ignored for CSV).
Table read_table(const std::string& path, const std::string& sqlite_table = "ratings");

}  // namespace reckon::stats
