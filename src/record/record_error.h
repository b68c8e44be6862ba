#pragma once
// A failure of the session database itself (disk full, I/O error, a file that
// is not a session database), as opposed to bad values handed to the
// recorder, which are InputError (common/error.h). The message names the
// file and says what SQLite said and what happened to the unsaved data.
#include <stdexcept>
#include <string>

namespace reckon::record {

class RecordError : public std::runtime_error {
 public:
  RecordError(const std::string& path, int sqlite_code, const std::string& what)
      : std::runtime_error("record: " + path + ": " + what), path_(path), detail_(what), sqlite_code_(sqlite_code) {}
  const std::string& path() const { return path_; }
  const std::string& detail() const { return detail_; }  // the message without "record: PATH: "
  // The primary SQLite result code (SQLITE_FULL, SQLITE_IOERR, ...); 0 if
  // the failure was not SQLite's.
  int sqlite_code() const { return sqlite_code_; }
  bool disk_full() const;

 private:
  std::string path_, detail_;
  int sqlite_code_;
};

}  // namespace reckon::record
