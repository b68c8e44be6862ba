#include "record/sqlite.h"

namespace reckon::record {

bool RecordError::disk_full() const { return sqlite_code_ == SQLITE_FULL; }

namespace sql {

Connection::Connection(const std::string& path, int flags) : path_(path) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordError(path, rc & 0xff, "cannot open: " + msg);
  }
  sqlite3_extended_result_codes(db_, 1);
  // A reader may meet the writer's checkpoint; wait rather than fail.
  sqlite3_busy_timeout(db_, 2000);
}

Connection::~Connection() { sqlite3_close_v2(db_); }

void Connection::fail(int rc, const std::string& doing) const {
  const std::string msg = sqlite3_errmsg(db_), str = sqlite3_errstr(rc);
  throw RecordError(path_, rc & 0xff, doing + ": " + msg + (msg == str ? "" : " (" + str + ")"));
}

void Connection::exec(const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    sqlite3_free(err);
    fail(rc, "executing '" + sql.substr(0, 60) + "'");
  }
}

std::int64_t Connection::query_int(const std::string& sql) {
  Statement s(*this, sql);
  return s.step() ? s.integer(0) : 0;
}

void Connection::rollback_quietly() noexcept {
  if (in_transaction()) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

Statement::Statement(Connection& c, const std::string& sql) : c_(c), sql_(sql) {
  const int rc = sqlite3_prepare_v3(c.raw(), sql.c_str(), -1, SQLITE_PREPARE_PERSISTENT, &st_, nullptr);
  if (rc != SQLITE_OK) c.fail(rc, "preparing '" + sql.substr(0, 60) + "'");
}

Statement::~Statement() { sqlite3_finalize(st_); }

Statement& Statement::bind(int i, double v) {
  if (const int rc = sqlite3_bind_double(st_, i, v); rc != SQLITE_OK) c_.fail(rc, "binding");
  return *this;
}
Statement& Statement::bind(int i, std::int64_t v) {
  if (const int rc = sqlite3_bind_int64(st_, i, v); rc != SQLITE_OK) c_.fail(rc, "binding");
  return *this;
}
Statement& Statement::bind(int i, std::string_view v) {
  if (const int rc = sqlite3_bind_text(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT); rc != SQLITE_OK)
    c_.fail(rc, "binding");
  return *this;
}
Statement& Statement::bind(int i, const std::optional<double>& v) {
  if (v) return bind(i, *v);
  if (const int rc = sqlite3_bind_null(st_, i); rc != SQLITE_OK) c_.fail(rc, "binding");
  return *this;
}
Statement& Statement::bind(int i, const std::optional<std::int64_t>& v) {
  if (v) return bind(i, *v);
  if (const int rc = sqlite3_bind_null(st_, i); rc != SQLITE_OK) c_.fail(rc, "binding");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3_reset(st_);
  c_.fail(rc, "running '" + sql_.substr(0, 60) + "'");
}

void Statement::run() {
  while (step()) {}
  sqlite3_reset(st_);  // bindings stay: the next row rebinds every one
}

void Statement::reset() {
  sqlite3_reset(st_);
  sqlite3_clear_bindings(st_);
}

std::string Statement::text(int i) const {
  const unsigned char* p = sqlite3_column_text(st_, i);
  return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(st_, i)))
           : std::string();
}
std::optional<double> Statement::optional_real(int i) const {
  if (is_null(i)) return std::nullopt;
  return real(i);
}
std::optional<std::int64_t> Statement::optional_integer(int i) const {
  if (is_null(i)) return std::nullopt;
  return integer(i);
}

}  // namespace sql
}  // namespace reckon::record
