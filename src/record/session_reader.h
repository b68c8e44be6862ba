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

// One row of the pass_summary view (docs/record.md): a rated, complete pass
// with the column names of the thesis's tables in data/thesis.
struct PassSummary {
  PassId pass_id = 0;
  int test_point = 0;  // WXYZ; 0 for an unnumbered point
  std::string point;   // the point's label
  PointKind kind = PointKind::matrix;
  double tau_d_ms = 0;                  // Table F.3's tau_d (planned), ms
  std::optional<double> tau_d_true_ms;  // tau_d,true (achieved), ms
  std::string compensation;
  int rp = 0;              // research pilot number
  std::string group;       // "Pilot" or "FTE" (the pilot's recorded role)
  Task task = Task::t1A;
  int pior = 0, chr = 0;   // PIO and Cooper-Harper ratings
  std::optional<double> rmste_deg, rmsde_deg, pct_desired, pct_adequate;
  std::string comment;
};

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
  std::vector<TestPoint> test_points() const;      // by number (unnumbered last, in planned order)
  std::vector<Pass> passes() const;                // in the order flown
  std::vector<Rating> ratings() const;             // by pass
  std::vector<Event> events() const;               // in the order written
  std::vector<Sample> samples(PassId pass) const;  // in the order recorded
  std::vector<TelemetryArrival> telemetry(PassId pass) const;
  // The pass_summary view, by pass id (the one definition of what the
  // statistics read: rated, complete passes).
  std::vector<PassSummary> pass_summary() const;

 private:
  std::unique_ptr<sql::Connection> db_;
};

// InputError("pass", id, "no such pass in the session (its passes: ...)")
// unless the session holds that pass.
void require_pass(const SessionReader& reader, PassId pass);

// Opens db_path for reading as a session database. Every way it is not one
// (no such file, not SQLite, another application's SQLite file, a newer
// schema, no session in it) is InputError("db", db_path, why), so a command
// line can report it as bad input.
std::unique_ptr<SessionReader> open_session_reader(const std::string& db_path);

namespace detail {
// Shared by the reader and SessionRecorder::resume.
std::vector<Session> load_sessions(sql::Connection& db);
}  // namespace detail

}  // namespace reckon::record
