#include "record/session_recorder.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "record/schema.h"
#include "record/session_reader.h"
#include "record/sqlite.h"

namespace reckon::record {
namespace {

// Why a path cannot be opened for writing, in words a conductor can act on.
std::string diagnose_unwritable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::exists(dir, ec)) return "the folder " + dir.string() + " does not exist";
  if (!fs::is_directory(dir, ec)) return dir.string() + " is not a folder";
  if (fs::is_directory(p, ec)) return "it is a folder, not a file";
  return "the file or its folder is not writable (read-only file or file system?)";
}

bool is_open_failure(int code) {
  return code == SQLITE_CANTOPEN || code == SQLITE_READONLY || code == SQLITE_PERM || code == SQLITE_AUTH;
}

}  // namespace

void RecorderOptions::validate() const {
  if (!(commit_interval_s >= 0.01 && commit_interval_s <= 1.0))
    throw InputError("recorder.commit_interval_s", format_number(commit_interval_s),
                     "must lie in 0.01-1 s (a kill -9 loses at most one interval)");
  if (sample_capacity < 2 || sample_capacity > (std::size_t{1} << 26))
    throw InputError("recorder.sample_capacity", std::to_string(sample_capacity), "must lie in 2-2^26");
  if (telemetry_capacity < 2 || telemetry_capacity > (std::size_t{1} << 26))
    throw InputError("recorder.telemetry_capacity", std::to_string(telemetry_capacity), "must lie in 2-2^26");
  if (max_database_bytes < 0)
    throw InputError("recorder.max_database_bytes", std::to_string(max_database_bytes), "must be >= 0 (0: no cap)");
}

SessionRecorder::SessionRecorder(const std::string& path, RecorderOptions options)
    : path_(path),
      options_((options.validate(), std::move(options))),
      samples_(options_.sample_capacity),
      telemetry_(options_.telemetry_capacity) {
  try {
    db_ = std::make_unique<sql::Connection>(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    // SQLite falls back to read-only on a write-protected file; a recorder
    // that cannot write must say so now, not at its first commit.
    if (sqlite3_db_readonly(db_->raw(), "main") == 1) throw RecordError(path, SQLITE_READONLY, "opened read-only");
    sql::Statement wal(*db_, "PRAGMA journal_mode = WAL");
    if (!wal.step() || wal.text(0) != "wal")
      throw RecordError(path, 0, "the file system does not support WAL mode (journal_mode = " + wal.text(0) + ")");
  } catch (const RecordError& e) {
    if (e.sqlite_code() == SQLITE_NOTADB) throw;
    if (is_open_failure(e.sqlite_code()) || e.sqlite_code() == SQLITE_IOERR)
      throw InputError("db", path, "cannot be written: " + diagnose_unwritable(path) + " (SQLite: " + e.detail() + ")");
    throw;
  }
  db_->exec(options_.durability == Durability::full ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
  if (options_.max_database_bytes > 0) {
    const auto page = db_->query_int("PRAGMA page_size");
    db_->exec("PRAGMA max_page_count = " +
              std::to_string(std::max<std::int64_t>(1, options_.max_database_bytes / page)));
  }
  create_or_check_schema(*db_, options_.station_version);
  // After the schema: a version 1 upgrade rebuilds a referenced table.
  db_->exec("PRAGMA foreign_keys = ON");
  insert_sample_ = std::make_unique<sql::Statement>(
      *db_,
      "INSERT INTO sample (pass_id, t_s, theta_T_deg, theta_D_deg, theta_pred_deg, theta_pred_display_deg, stick, "
      "elevator_deg, q_deg_s, alpha_deg, measured_latency_s, estimator_us, render_us, missed_deadline) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert_telemetry_ = std::make_unique<sql::Statement>(
      *db_,
      "INSERT INTO telemetry (pass_id, arrival_t_s, sender_time_s, alpha_deg, q_deg_s, theta_deg) "
      "VALUES (?, ?, ?, ?, ?, ?)");
  writer_ = std::thread([this] { writer_loop(); });
}

SessionRecorder::~SessionRecorder() {
  {
    std::lock_guard g(wake_mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (writer_.joinable()) writer_.join();
  try {
    flush();  // the last try; a failure here is what status() would have said
  } catch (const std::exception&) {}
  std::lock_guard g(db_mutex_);
  insert_sample_.reset();
  insert_telemetry_.reset();
  db_.reset();
}

bool SessionRecorder::holds_session() const {
  std::lock_guard g(db_mutex_);
  return db_->query_int("SELECT count(*) FROM session") > 0;
}

void SessionRecorder::require_session(const char* doing) const {
  if (session_id_ == 0)
    throw InputError("session", path_, std::string("no session to ") + doing + ": call begin_session or resume first");
}

template <class F>
void SessionRecorder::transact(F&& fn) {
  db_->exec("BEGIN IMMEDIATE");
  try {
    const auto [samples_end, telemetry_end] = insert_queued();
    const auto dropped = dropped_samples_.load() + dropped_telemetry_.load();
    if (dropped > dropped_noted_ && session_id_ != 0) {
      Event e;
      e.kind = "dropped_rows";
      e.text = std::to_string(dropped - dropped_noted_) + " samples or telemetry rows refused: the queue was full";
      insert_event(e);
    }
    fn();
    db_->exec("COMMIT");
    committed_samples_ += static_cast<std::int64_t>(samples_end - samples_.begin());
    committed_telemetry_ += static_cast<std::int64_t>(telemetry_end - telemetry_.begin());
    samples_.release(samples_end);
    telemetry_.release(telemetry_end);
    if (session_id_ != 0) dropped_noted_ = dropped;
    ++commits_;
    last_error_.clear();
  } catch (const RecordError& e) {
    db_->rollback_quietly();
    ++failed_commits_;
    last_error_ =
        std::string(e.what()) + "; " + std::to_string(samples_.size()) + " samples wait in memory and are retried";
    throw;
  } catch (...) {
    db_->rollback_quietly();
    throw;
  }
}

std::pair<std::uint64_t, std::uint64_t> SessionRecorder::insert_queued() {
  const std::uint64_t s_end = samples_.end();
  for (std::uint64_t i = samples_.begin(); i != s_end; ++i) {
    const auto& [pass, s] = samples_.at(i);
    auto& q = *insert_sample_;
    q.bind(1, pass).bind(2, s.t_s).bind(3, s.theta_T_deg).bind(4, s.theta_D_deg).bind(5, s.theta_pred_deg);
    q.bind(6, s.theta_pred_display_deg).bind(7, s.stick).bind(8, s.elevator_deg).bind(9, s.q_deg_s);
    q.bind(10, s.alpha_deg).bind(11, s.measured_latency_s).bind(12, s.estimator_us).bind(13, s.render_us);
    q.bind(14, static_cast<std::int64_t>(s.missed_deadline ? 1 : 0));
    q.run();
  }
  const std::uint64_t t_end = telemetry_.end();
  for (std::uint64_t i = telemetry_.begin(); i != t_end; ++i) {
    const auto& [pass, a] = telemetry_.at(i);
    auto& q = *insert_telemetry_;
    q.bind(1, pass).bind(2, a.arrival_t_s).bind(3, a.sender_time_s).bind(4, a.alpha_deg).bind(5, a.q_deg_s);
    q.bind(6, a.theta_deg);
    q.run();
  }
  return {s_end, t_end};
}

void SessionRecorder::writer_loop() {
  const auto interval = std::chrono::duration<double>(options_.commit_interval_s);
  std::unique_lock lk(wake_mutex_);
  while (!stop_) {
    wake_.wait_for(lk, interval, [this] { return stop_; });
    if (stop_) break;
    lk.unlock();
    {
      std::lock_guard g(db_mutex_);
      const bool pending = samples_.size() != 0 || telemetry_.size() != 0 ||
                           (session_id_ != 0 && dropped_samples_.load() + dropped_telemetry_.load() > dropped_noted_);
      if (pending) {
        try {
          transact([] {});
        } catch (const std::exception&) {
          // Kept in last_error_ for status(); the rows stay queued.
        }
      }
    }
    lk.lock();
  }
}

void SessionRecorder::flush() {
  std::lock_guard g(db_mutex_);
  transact([] {});
}

SessionId SessionRecorder::begin_session(Session s) {
  s.validate();
  std::lock_guard g(db_mutex_);
  if (session_id_ != 0 || db_->query_int("SELECT count(*) FROM session") != 0)
    throw InputError("session", path_, "the database already holds a session: resume it (one database per session)");
  if (s.started_unix_s == 0) s.started_unix_s = now_unix_s();
  SessionId id = 0;
  transact([&] {
    sql::Statement q(*db_,
                     "INSERT INTO session (started_unix_s, seed, station_version, settings_json, label) "
                     "VALUES (?, ?, ?, ?, ?)");
    q.bind(1, s.started_unix_s).bind(2, static_cast<std::int64_t>(s.seed)).bind(3, s.station_version);
    q.bind(4, s.settings_json).bind(5, s.label).run();
    id = db_->last_insert_rowid();
  });
  session_id_ = id;
  return id;
}

ResumeReport SessionRecorder::resume() {
  std::lock_guard g(db_mutex_);
  if (session_id_ != 0)
    throw InputError("session", path_, "already attached to session " + std::to_string(session_id_));
  const auto sessions = detail::load_sessions(*db_);
  if (sessions.empty()) throw InputError("session", path_, "the database holds no session to resume: begin_session");
  if (sessions.size() > 1)
    throw RecordError(path_, 0, "holds " + std::to_string(sessions.size()) + " sessions; a session database holds one");
  ResumeReport report;
  report.session = sessions.front();
  session_id_ = report.session.id;  // the events below belong to it
  try {
    transact([&] {
      sql::Statement open(*db_,
                          "SELECT p.id, p.start_unix_s, (SELECT max(t_s) FROM sample WHERE pass_id = p.id) "
                          "FROM pass p WHERE p.session_id = ? AND p.status = 'open' ORDER BY p.id");
      open.bind(1, session_id_.load());
      std::vector<std::tuple<PassId, double, std::optional<double>>> left_open;
      while (open.step()) left_open.emplace_back(open.integer(0), open.real(1), open.optional_real(2));
      sql::Statement mark(*db_, "UPDATE pass SET status = 'incomplete', end_unix_s = ? WHERE id = ?");
      for (const auto& [id, start, last_t] : left_open) {
        mark.bind(1, start + last_t.value_or(0.0)).bind(2, id).run();
        Event e;
        e.pass = id;
        e.t_s = last_t;
        e.kind = "resume";
        e.text = "pass left open by a stopped recorder, marked incomplete at its last sample";
        insert_event(e);
        report.marked_incomplete.push_back(id);
      }
      Event e;
      e.kind = "resume";
      e.text = "recorder resumed the session";
      insert_event(e);
      report.complete_passes =
          static_cast<int>(db_->query_int("SELECT count(*) FROM pass WHERE status = 'complete' AND session_id = " +
                                          std::to_string(session_id_.load())));
    });
  } catch (...) {
    session_id_ = 0;
    throw;
  }
  // Count drops from here on only.
  dropped_noted_ = dropped_samples_.load() + dropped_telemetry_.load();
  return report;
}

void SessionRecorder::add_pilot(const Pilot& p) {
  p.validate();
  std::lock_guard g(db_mutex_);
  require_session("add a pilot to");
  sql::Statement dup(*db_, "SELECT count(*) FROM pilot WHERE session_id = ? AND number = ?");
  dup.bind(1, session_id_.load()).bind(2, p.number);
  if (dup.step() && dup.integer(0) > 0)
    throw InputError("pilot.number", std::to_string(p.number), "is already a pilot of this session");
  transact([&] {
    sql::Statement q(*db_, "INSERT INTO pilot (session_id, number, experience_hours, role) VALUES (?, ?, ?, ?)");
    q.bind(1, session_id_.load()).bind(2, p.number).bind(3, p.experience_hours).bind(4, to_string(p.role)).run();
  });
}

void SessionRecorder::add_test_point(const TestPoint& p) {
  p.validate();
  const std::string label = p.effective_label();
  std::lock_guard g(db_mutex_);
  require_session("add a test point to");
  if (p.number != 0) {
    sql::Statement dup(*db_, "SELECT count(*) FROM test_point WHERE session_id = ? AND number = ?");
    dup.bind(1, session_id_.load()).bind(2, p.number);
    if (dup.step() && dup.integer(0) > 0)
      throw InputError("test_point.number", std::to_string(p.number), "is already a test point of this session");
  }
  sql::Statement dup(*db_, "SELECT count(*) FROM test_point WHERE session_id = ? AND label = ?");
  dup.bind(1, session_id_.load()).bind(2, label);
  if (dup.step() && dup.integer(0) > 0)
    throw InputError("test_point.label", label, "is already a test point of this session");
  transact([&] {
    sql::Statement q(*db_,
                     "INSERT INTO test_point (session_id, number, label, pilot_number, added_delay_s, compensation, "
                     "compensated_delay_s, task, planned_order, kind, perturbation_json) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    q.bind(1, session_id_.load());
    if (p.number != 0) q.bind(2, p.number);
    q.bind(3, label);
    if (p.pilot_number != 0) q.bind(4, p.pilot_number);
    q.bind(5, p.added_delay_s).bind(6, p.compensation).bind(7, p.compensated_delay_s).bind(8, to_string(p.task));
    q.bind(9, p.planned_order).bind(10, to_string(p.kind)).bind(11, p.perturbation_json).run();
  });
}

PassId SessionRecorder::begin_pass(int test_point_number, int pilot_number, double start_unix_s) {
  return begin_pass(std::to_string(test_point_number), pilot_number, start_unix_s, "pass.test_point_number");
}

PassId SessionRecorder::begin_pass(const std::string& test_point_label, int pilot_number, double start_unix_s) {
  return begin_pass(test_point_label, pilot_number, start_unix_s, "pass.test_point_label");
}

PassId SessionRecorder::begin_pass(const std::string& label, int pilot_number, double start_unix_s,
                                   const char* point_field) {
  if (!(start_unix_s >= 0) || !std::isfinite(start_unix_s))
    throw InputError("pass.start_unix_s", format_number(start_unix_s), "must be a Unix time in s (0: now)");
  std::lock_guard g(db_mutex_);
  require_session("begin a pass in");
  if (const auto open = open_pass_.load(); open != 0)
    throw InputError("pass", std::to_string(open), "is still open: end_pass or void_pass it first");
  sql::Statement tp(*db_, "SELECT id, added_delay_s FROM test_point WHERE session_id = ? AND label = ?");
  tp.bind(1, session_id_.load()).bind(2, label);
  if (!tp.step()) throw InputError(point_field, label, "is not a test point of this session");
  const auto tp_id = tp.integer(0);
  const double delay_s = tp.real(1);
  sql::Statement pl(*db_, "SELECT id FROM pilot WHERE session_id = ? AND number = ?");
  pl.bind(1, session_id_.load()).bind(2, pilot_number);
  if (!pl.step()) throw InputError("pass.pilot_number", std::to_string(pilot_number), "is not a pilot of this session");
  const auto pilot_id = pl.integer(0);
  if (start_unix_s == 0) start_unix_s = now_unix_s();
  PassId id = 0;
  transact([&] {
    sql::Statement q(*db_,
                     "INSERT INTO pass (session_id, test_point_id, pilot_id, start_unix_s, status, planned_delay_s) "
                     "VALUES (?, ?, ?, ?, 'open', ?)");
    q.bind(1, session_id_.load()).bind(2, tp_id).bind(3, pilot_id).bind(4, start_unix_s).bind(5, delay_s).run();
    id = db_->last_insert_rowid();
  });
  open_pass_.store(id, std::memory_order_release);
  return id;
}

bool SessionRecorder::record_sample(PassId pass, const Sample& s) {
  s.validate();
  if (pass == 0 || pass != open_pass_.load(std::memory_order_acquire))
    throw InputError("sample.pass", std::to_string(pass), "is not the open pass");
  if (pass == last_sample_pass_ && s.t_s < last_sample_t_)
    throw InputError("sample.t_s", format_number(s.t_s),
                     "goes back in time (the previous frame was at " + format_number(last_sample_t_) + " s)");
  if (!samples_.push({pass, s})) {
    dropped_samples_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  last_sample_pass_ = pass;
  last_sample_t_ = s.t_s;
  return true;
}

bool SessionRecorder::record_telemetry(PassId pass, const TelemetryArrival& a) {
  a.validate();
  if (pass == 0 || pass != open_pass_.load(std::memory_order_acquire))
    throw InputError("telemetry.pass", std::to_string(pass), "is not the open pass");
  if (pass == last_telemetry_pass_ && a.arrival_t_s < last_telemetry_t_)
    throw InputError("telemetry.arrival_t_s", format_number(a.arrival_t_s),
                     "goes back in time (the previous arrival was at " + format_number(last_telemetry_t_) + " s)");
  if (!telemetry_.push({pass, a})) {
    dropped_telemetry_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  last_telemetry_pass_ = pass;
  last_telemetry_t_ = a.arrival_t_s;
  return true;
}

void SessionRecorder::end_pass(PassId pass, const PassMetrics& m, double end_unix_s) {
  m.validate();
  if (!(end_unix_s >= 0) || !std::isfinite(end_unix_s))
    throw InputError("pass.end_unix_s", format_number(end_unix_s), "must be a Unix time in s (0: now)");
  std::lock_guard g(db_mutex_);
  require_session("end a pass in");
  if (pass == 0 || pass != open_pass_.load()) throw InputError("pass", std::to_string(pass), "is not the open pass");
  if (end_unix_s == 0) end_unix_s = now_unix_s();
  transact([&] {
    sql::Statement q(*db_,
                     "UPDATE pass SET status = 'complete', end_unix_s = ?, achieved_delay_s = ?, rmste_deg = ?, "
                     "rmsde_deg = ?, percent_desired = ?, percent_adequate = ? WHERE id = ?");
    q.bind(1, end_unix_s).bind(2, m.achieved_delay_s).bind(3, m.rmste_deg).bind(4, m.rmsde_deg);
    q.bind(5, m.percent_desired).bind(6, m.percent_adequate).bind(7, pass).run();
  });
  open_pass_.store(0, std::memory_order_release);
}

void SessionRecorder::void_pass(PassId pass, const std::string& reason) {
  if (reason.empty()) throw InputError("pass.void_reason", "''", "say why the pass is voided");
  std::lock_guard g(db_mutex_);
  require_session("void a pass in");
  sql::Statement st(*db_, "SELECT status FROM pass WHERE id = ? AND session_id = ?");
  st.bind(1, pass).bind(2, session_id_.load());
  if (!st.step()) throw InputError("pass", std::to_string(pass), "is not a pass of this session");
  if (st.text(0) == "voided") throw InputError("pass", std::to_string(pass), "is already voided");
  transact([&] {
    sql::Statement q(*db_,
                     "UPDATE pass SET status = 'voided', void_reason = ?, end_unix_s = coalesce(end_unix_s, ?) "
                     "WHERE id = ?");
    q.bind(1, reason).bind(2, now_unix_s()).bind(3, pass).run();
  });
  if (open_pass_.load() == pass) open_pass_.store(0, std::memory_order_release);
}

void SessionRecorder::add_rating(const Rating& r) {
  r.validate();
  std::lock_guard g(db_mutex_);
  require_session("rate a pass in");
  sql::Statement st(*db_,
                    "SELECT status, (SELECT count(*) FROM rating WHERE pass_id = pass.id) FROM pass "
                    "WHERE id = ? AND session_id = ?");
  st.bind(1, r.pass).bind(2, session_id_.load());
  if (!st.step()) throw InputError("rating.pass", std::to_string(r.pass), "is not a pass of this session");
  if (st.text(0) != "complete")
    throw InputError("rating.pass", std::to_string(r.pass), "is " + st.text(0) + "; only a complete pass is rated");
  if (st.integer(1) > 0) throw InputError("rating.pass", std::to_string(r.pass), "is already rated");
  transact([&] {
    sql::Statement q(*db_,
                     "INSERT INTO rating (pass_id, cooper_harper, pio, comment, rated_unix_s) VALUES (?, ?, ?, ?, ?)");
    q.bind(1, r.pass).bind(2, r.cooper_harper).bind(3, r.pio).bind(4, r.comment);
    q.bind(5, r.rated_unix_s == 0 ? now_unix_s() : r.rated_unix_s).run();
  });
}

void SessionRecorder::add_event(Event e) {
  e.validate();
  std::lock_guard g(db_mutex_);
  require_session("add an event to");
  if (e.pass) {
    sql::Statement st(*db_, "SELECT count(*) FROM pass WHERE id = ? AND session_id = ?");
    st.bind(1, *e.pass).bind(2, session_id_.load());
    if (!st.step() || st.integer(0) == 0)
      throw InputError("event.pass", std::to_string(*e.pass), "is not a pass of this session");
  }
  transact([&] { insert_event(e); });
}

void SessionRecorder::insert_event(const Event& e) {
  sql::Statement q(*db_,
                   "INSERT INTO event (session_id, pass_id, time_unix_s, t_s, kind, text) VALUES (?, ?, ?, ?, ?, ?)");
  q.bind(1, session_id_.load())
      .bind(2, e.pass)
      .bind(3, e.time_unix_s == 0 ? now_unix_s() : e.time_unix_s)
      .bind(4, e.t_s);
  q.bind(5, e.kind).bind(6, e.text).run();
}

RecorderStatus SessionRecorder::status() const {
  std::lock_guard g(db_mutex_);
  RecorderStatus s;
  s.committed_samples = committed_samples_;
  s.committed_telemetry = committed_telemetry_;
  s.queued_samples = samples_.size();
  s.queued_telemetry = telemetry_.size();
  s.dropped_samples = dropped_samples_.load();
  s.dropped_telemetry = dropped_telemetry_.load();
  s.commits = commits_;
  s.failed_commits = failed_commits_;
  s.last_error = last_error_;
  s.writing = last_error_.empty();
  return s;
}

}  // namespace reckon::record
