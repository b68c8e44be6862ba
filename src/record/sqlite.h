#pragma once
// A thin RAII face on the SQLite C API, for this module only: one connection,
// prepared statements with typed binds and columns, every failure turned into
// RecordError naming the file. Optional values map to SQL NULL.
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "record/record_error.h"

namespace reckon::record::sql {

class Statement;

class Connection {
 public:
  // flags: SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE or SQLITE_OPEN_READONLY.
  Connection(const std::string& path, int flags);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void exec(const std::string& sql);
  std::int64_t query_int(const std::string& sql);  // first column of the first row
  std::int64_t last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
  bool in_transaction() const { return sqlite3_get_autocommit(db_) == 0; }
  // ROLLBACK if a transaction is open; never throws (used on error paths).
  void rollback_quietly() noexcept;
  [[noreturn]] void fail(int rc, const std::string& doing) const;

  sqlite3* raw() const { return db_; }
  const std::string& path() const { return path_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Statement {
 public:
  Statement(Connection& c, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Binds are 1-based, as in SQLite.
  Statement& bind(int i, double v);
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, std::string_view v);
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const std::optional<double>& v);
  Statement& bind(int i, const std::optional<std::int64_t>& v);

  bool step();   // true: a row is ready; false: done
  void run();    // step to completion, then reset
  void reset();  // ready to bind and step again

  // Columns are 0-based, as in SQLite.
  bool is_null(int i) const { return sqlite3_column_type(st_, i) == SQLITE_NULL; }
  double real(int i) const { return sqlite3_column_double(st_, i); }
  std::int64_t integer(int i) const { return sqlite3_column_int64(st_, i); }
  std::string text(int i) const;
  std::optional<double> optional_real(int i) const;
  std::optional<std::int64_t> optional_integer(int i) const;

 private:
  Connection& c_;
  sqlite3_stmt* st_ = nullptr;
  std::string sql_;
};

}  // namespace reckon::record::sql
