#pragma once
// Checking a session database after the fact (`reckon record check`), for
// instance after the station was killed: SQLite's own PRAGMA integrity_check
// and what each pass holds of committed frames and telemetry arrivals. Opens
// the file read-only, so it can run beside a recorder that is still writing.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "record/rows.h"

namespace reckon::record {

struct PassCheck {
  PassId id = 0;
  int test_point = 0;  // WXYZ
  int pilot = 0;       // RP
  PassStatus status = PassStatus::open;
  bool rated = false;
  std::int64_t samples = 0, telemetry = 0;  // committed rows
  std::optional<double> last_sample_t_s;    // pass clock of the last committed frame
  std::optional<double> last_telemetry_t_s;
};

struct SessionCheck {
  std::string db_path;
  int schema_version = 0;
  // integrity_check's rows: {"ok"} for a sound file, else SQLite's messages
  // (at most 100).
  std::vector<std::string> integrity;
  bool ok() const { return integrity.size() == 1 && integrity.front() == "ok"; }
  std::vector<PassCheck> passes;  // in the order flown; empty unless ok()
  std::int64_t samples = 0, telemetry = 0;  // totals over the passes
};

// InputError("db", db_path, ...) for a file that is not a session database
// (as open_session_reader); a damaged one is reported in `integrity`.
SessionCheck check_session(const std::string& db_path);

}  // namespace reckon::record
