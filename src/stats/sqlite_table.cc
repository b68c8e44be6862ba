#include "stats/sqlite_table.h"

#include <sqlite3.h>

#include <cctype>
#include <memory>

#include "common/error.h"

namespace reckon::stats {

Table read_sqlite_table(const std::string& path, const std::string& table) {
  for (char c : table)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw InputError("table", "'" + table + "'", "a table name is letters, digits and '_'");
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(raw);
    throw InputError("data", path, "cannot open SQLite database");
  }
  std::unique_ptr<sqlite3, decltype(&sqlite3_close)> db(raw, sqlite3_close);
  sqlite3_stmt* st = nullptr;
  const std::string sql = "SELECT * FROM " + table;
  if (sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
    throw InputError("table", "'" + table + "'", std::string("not readable in ") + path + ": " + sqlite3_errmsg(db.get()));
  std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)> stmt(st, sqlite3_finalize);
  Table t;
  t.source = path + ":" + table;
  const int n = sqlite3_column_count(st);
  for (int i = 0; i < n; ++i) t.columns.emplace_back(sqlite3_column_name(st, i));
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    std::vector<std::string> row;
    for (int i = 0; i < n; ++i) {
      const unsigned char* v = sqlite3_column_text(st, i);  // NULL -> empty cell
      row.emplace_back(v ? reinterpret_cast<const char*>(v) : "");
    }
    t.rows.push_back(std::move(row));
  }
  if (rc != SQLITE_DONE) throw InputError("data", path, std::string("read failed: ") + sqlite3_errmsg(db.get()));
  return t;
}

}  // namespace reckon::stats
