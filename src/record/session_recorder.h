#pragma once
// SessionRecorder: writes one session's database (one SQLite file per
// session, WAL mode) while the station flies.
//
// Threads. record_sample() and record_telemetry() are for the real-time
// loop: each validates the row (a dozen comparisons), copies it into a
// preallocated single-producer ring (spsc_ring.h) and returns; no
// allocation, no lock, no system call. Each of the two may be called from
// one thread only (it may be a different thread for each). A writer thread
// owned by the recorder wakes every commit_interval_s and commits everything
// queued in one transaction. Everything else (begin_session, add_pilot,
// begin_pass, end_pass, add_rating, ...) runs on the caller's thread under
// the database lock and may wait for one commit: call them between passes,
// not per frame.
//
// Crash safety. A commit every commit_interval_s (0.25 s) means a kill -9
// loses only what was queued since the last commit; WAL mode keeps the file
// consistent at any instant. With synchronous = FULL (the default) each
// commit is also on the disk before it counts, so a power cut or kernel crash
// loses no more than a kill does; NORMAL would leave the last commits in the
// operating system's cache (safe against kill -9, not against power loss).
// FULL costs one fsync per commit on the writer thread, which at four
// commits a second does not matter (docs/record.md, Benchmarks).
//
// Failures. A commit that fails (disk full, I/O error) is rolled back and
// its rows stay queued and are retried at the next interval; status() says
// what failed. While the ring is full, further rows are refused (the call
// returns false) and counted; the count is written to the event table when
// the writer next succeeds. Rows already committed are never touched.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "record/rows.h"
#include "record/spsc_ring.h"

namespace reckon::record {

namespace sql {
class Connection;
class Statement;
}  // namespace sql

enum class Durability { normal, full };  // PRAGMA synchronous

struct RecorderOptions {
  double commit_interval_s = 0.25;           // writer period; 0.01-1 s
  std::size_t sample_capacity = 1 << 15;     // frames held in memory (18 min at 30 Hz)
  std::size_t telemetry_capacity = 1 << 16;  // arrivals held (8 min at 130 Hz)
  Durability durability = Durability::full;
  // A cap on the database file (PRAGMA max_page_count); 0: none. Commits that
  // would pass it fail as a full disk does.
  std::int64_t max_database_bytes = 0;
  std::string station_version = "reckon";
  void validate() const;
};

struct RecorderStatus {
  std::int64_t committed_samples = 0, committed_telemetry = 0;
  std::size_t queued_samples = 0, queued_telemetry = 0;
  std::int64_t dropped_samples = 0, dropped_telemetry = 0;  // refused: ring full
  std::int64_t commits = 0, failed_commits = 0;
  bool writing = true;     // false while commits fail
  std::string last_error;  // the last failed commit's message, "" if none
};

struct ResumeReport {
  Session session;
  std::vector<PassId> marked_incomplete;  // passes left open by the crash
  int complete_passes = 0;
};

class SessionRecorder {
 public:
  // Opens or creates `path` (schema and pragmas) and starts the writer.
  // Throws InputError("db", path, ...) when the file cannot be opened for
  // writing (no such folder, read-only), RecordError when it is not a
  // session database this build writes.
  explicit SessionRecorder(const std::string& path, RecorderOptions options = {});
  // Commits what is queued (a final try) and stops the writer.
  ~SessionRecorder();
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  // A new database: writes the session row. InputError if it holds one.
  SessionId begin_session(Session s);
  // An existing database: finds its session and marks every pass left open
  // as incomplete (end time = its last sample). InputError if it has none.
  ResumeReport resume();
  bool has_session() const { return session_id_ != 0; }  // begun or resumed here
  bool holds_session() const;                            // the file holds one (begun here or before)

  void add_pilot(const Pilot& p);           // InputError: duplicate number
  void add_test_point(const TestPoint& p);  // InputError: duplicate number or label

  // Opens a pass of a known test point and pilot; at most one is open.
  // start_unix_s: 0 stamps now. planned_delay_s is the point's added delay.
  PassId begin_pass(int test_point_number, int pilot_number, double start_unix_s = 0);
  // The same, naming the point by its label (points without a number).
  PassId begin_pass(const std::string& test_point_label, int pilot_number, double start_unix_s = 0);

  // Real-time thread. The pass must be the open one; t_s non-decreasing
  // within a pass. Throws InputError on a bad value; returns false (and
  // counts it) when the ring is full.
  [[nodiscard]] bool record_sample(PassId pass, const Sample& s);
  [[nodiscard]] bool record_telemetry(PassId pass, const TelemetryArrival& a);

  // Commits the pass's queued rows and its metrics in one transaction and
  // marks it complete. Call after its last record_sample.
  void end_pass(PassId pass, const PassMetrics& m, double end_unix_s = 0);
  // The conductor throws a pass out (open, complete or incomplete).
  void void_pass(PassId pass, const std::string& reason);
  // One rating per complete pass.
  void add_rating(const Rating& r);
  void add_event(Event e);

  // Commits everything queued now, on the caller's thread. Throws RecordError
  // if the commit fails (the rows stay queued).
  void flush();

  RecorderStatus status() const;
  const std::string& path() const { return path_; }
  SessionId session_id() const { return session_id_; }

 private:
  PassId begin_pass(const std::string& label, int pilot_number, double start_unix_s, const char* point_field);
  struct QueuedSample {
    PassId pass;
    Sample s;
  };
  struct QueuedTelemetry {
    PassId pass;
    TelemetryArrival a;
  };

  void require_session(const char* doing) const;
  void writer_loop();
  // Under db_mutex_: inserts queued rows inside the open transaction; returns
  // the ring positions to release once it commits.
  std::pair<std::uint64_t, std::uint64_t> insert_queued();
  // Under db_mutex_: BEGIN, insert queued rows, fn(), COMMIT; releases the
  // rows on success, rolls back and rethrows on failure.
  template <class F>
  void transact(F&& fn);
  void note_dropped();
  void insert_event(const Event& e);

  std::string path_;
  RecorderOptions options_;
  std::atomic<SessionId> session_id_{0};

  mutable std::mutex db_mutex_;  // the connection and its statements
  std::unique_ptr<sql::Connection> db_;
  std::unique_ptr<sql::Statement> insert_sample_, insert_telemetry_;

  SpscRing<QueuedSample> samples_;
  SpscRing<QueuedTelemetry> telemetry_;
  std::atomic<PassId> open_pass_{0};
  // Producer-side state (each touched by its producer thread only).
  PassId last_sample_pass_ = 0, last_telemetry_pass_ = 0;
  double last_sample_t_ = 0, last_telemetry_t_ = 0;

  std::atomic<std::int64_t> dropped_samples_{0}, dropped_telemetry_{0};
  std::int64_t dropped_noted_ = 0;  // dropped rows already written as events (under db_mutex_)
  std::int64_t committed_samples_ = 0, committed_telemetry_ = 0, commits_ = 0, failed_commits_ = 0;
  std::string last_error_;

  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread writer_;
};

}  // namespace reckon::record
