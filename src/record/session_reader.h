#pragma once
// Reading a session database back (for `reckon record list/export` and the
// statistics): every table as its typed rows. Opens the file read-only, so it
// can run beside a recorder that is still writing (WAL lets one writer and
// many readers share the file).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "record/rows.h"

namespace reckon::record {

namespace sql {
class Connection;
}

class SessionReader {
 public:
  // Throws InputError("db", path, ...) if it cannot be opened, RecordError
  // if it is not a session database this build reads.
  explicit SessionReader(const std::string& path);
  ~SessionReader();
  SessionReader(const SessionReader&) = delete;
  SessionReader& operator=(const SessionReader&) = delete;

  int schema_version() const;
  std::vector<Session> sessions() const;           // one per file, by design
  std::vector<Pilot> pilots() const;               // by number
  std::vector<TestPoint> test_points() const;      // by number
  std::vector<Pass> passes() const;                // in the order flown
  std::vector<Rating> ratings() const;             // by pass
  std::vector<Event> events() const;               // in the order written
  std::vector<Sample> samples(PassId pass) const;  // in the order recorded
  std::vector<TelemetryArrival> telemetry(PassId pass) const;

 private:
  std::unique_ptr<sql::Connection> db_;
};

namespace detail {
// Shared by the reader and SessionRecorder::resume.
std::vector<Session> load_sessions(sql::Connection& db);
}  // namespace detail

}  // namespace reckon::record
