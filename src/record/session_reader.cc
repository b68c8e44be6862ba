#include "record/session_reader.h"

#include "common/error.h"
#include "record/schema.h"
#include "record/sqlite.h"

namespace reckon::record {

namespace detail {
std::vector<Session> load_sessions(sql::Connection& db) {
  sql::Statement q(db,
                   "SELECT id, started_unix_s, seed, station_version, settings_json, label FROM session ORDER BY id");
  std::vector<Session> out;
  while (q.step()) {
    Session s;
    s.id = q.integer(0);
    s.started_unix_s = q.real(1);
    s.seed = static_cast<std::uint64_t>(q.integer(2));
    s.station_version = q.text(3);
    s.settings_json = q.text(4);
    s.label = q.text(5);
    out.push_back(std::move(s));
  }
  return out;
}
}  // namespace detail

SessionReader::SessionReader(const std::string& path) {
  try {
    db_ = std::make_unique<sql::Connection>(path, SQLITE_OPEN_READONLY);
  } catch (const RecordError& e) {
    throw InputError("db", path, "cannot open for reading: " + e.detail());
  }
  check_schema_readable(*db_);
}

SessionReader::~SessionReader() = default;

int SessionReader::schema_version() const { return static_cast<int>(db_->query_int("PRAGMA user_version")); }

std::vector<Session> SessionReader::sessions() const { return detail::load_sessions(*db_); }

std::vector<Pilot> SessionReader::pilots() const {
  sql::Statement q(*db_, "SELECT number, experience_hours, role FROM pilot ORDER BY number");
  std::vector<Pilot> out;
  while (q.step()) {
    Pilot p;
    p.number = static_cast<int>(q.integer(0));
    p.experience_hours = q.real(1);
    p.role = parse_pilot_role("pilot.role", q.text(2));
    out.push_back(p);
  }
  return out;
}

std::vector<TestPoint> SessionReader::test_points() const {
  sql::Statement q(*db_,
                   "SELECT number, added_delay_s, compensation, compensated_delay_s, task, planned_order, kind, "
                   "perturbation_json, label, pilot_number FROM test_point "
                   "ORDER BY number IS NULL, number, pilot_number, planned_order, id");
  std::vector<TestPoint> out;
  while (q.step()) {
    TestPoint p;
    p.number = static_cast<int>(q.integer(0));
    p.added_delay_s = q.real(1);
    p.compensation = q.text(2);
    p.compensated_delay_s = q.optional_real(3);
    p.task = parse_task("test_point.task", q.text(4));
    p.planned_order = static_cast<int>(q.integer(5));
    p.kind = parse_point_kind("test_point.kind", q.text(6));
    p.perturbation_json = q.text(7);
    p.label = q.text(8);
    p.pilot_number = static_cast<int>(q.integer(9));  // NULL (any) reads as 0
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<Pass> SessionReader::passes() const {
  sql::Statement q(*db_,
                   "SELECT p.id, tp.number, pl.number, p.start_unix_s, p.end_unix_s, p.status, p.planned_delay_s, "
                   "p.achieved_delay_s, p.rmste_deg, p.rmsde_deg, p.percent_desired, p.percent_adequate, "
                   "p.void_reason, tp.label FROM pass p JOIN test_point tp ON tp.id = p.test_point_id "
                   "JOIN pilot pl ON pl.id = p.pilot_id ORDER BY p.id");
  std::vector<Pass> out;
  while (q.step()) {
    Pass p;
    p.id = q.integer(0);
    p.test_point_number = static_cast<int>(q.integer(1));
    p.pilot_number = static_cast<int>(q.integer(2));
    p.start_unix_s = q.real(3);
    p.end_unix_s = q.optional_real(4);
    p.status = parse_pass_status("pass.status", q.text(5));
    p.planned_delay_s = q.real(6);
    if (!q.is_null(8)) {
      // end_pass writes all five together.
      p.metrics = PassMetrics{q.real(7), q.real(8), q.real(9), q.real(10), q.real(11)};
    }
    p.void_reason = q.text(12);
    p.test_point_label = q.text(13);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<Rating> SessionReader::ratings() const {
  sql::Statement q(*db_, "SELECT pass_id, cooper_harper, pio, comment, rated_unix_s FROM rating ORDER BY pass_id");
  std::vector<Rating> out;
  while (q.step()) {
    Rating r;
    r.pass = q.integer(0);
    r.cooper_harper = static_cast<int>(q.integer(1));
    r.pio = static_cast<int>(q.integer(2));
    r.comment = q.text(3);
    r.rated_unix_s = q.real(4);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Event> SessionReader::events() const {
  sql::Statement q(*db_, "SELECT id, pass_id, time_unix_s, t_s, kind, text FROM event ORDER BY id");
  std::vector<Event> out;
  while (q.step()) {
    Event e;
    e.id = q.integer(0);
    e.pass = q.optional_integer(1);
    e.time_unix_s = q.real(2);
    e.t_s = q.optional_real(3);
    e.kind = q.text(4);
    e.text = q.text(5);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Sample> SessionReader::samples(PassId pass) const {
  sql::Statement q(*db_,
                   "SELECT t_s, theta_T_deg, theta_D_deg, theta_pred_deg, theta_pred_display_deg, stick, "
                   "elevator_deg, q_deg_s, alpha_deg, measured_latency_s, estimator_us, render_us, missed_deadline "
                   "FROM sample WHERE pass_id = ? ORDER BY id");
  q.bind(1, pass);
  std::vector<Sample> out;
  while (q.step()) {
    Sample s;
    s.t_s = q.real(0);
    s.theta_T_deg = q.real(1);
    s.theta_D_deg = q.real(2);
    s.theta_pred_deg = q.real(3);
    s.theta_pred_display_deg = q.real(4);
    s.stick = q.real(5);
    s.elevator_deg = q.real(6);
    s.q_deg_s = q.real(7);
    s.alpha_deg = q.real(8);
    s.measured_latency_s = q.real(9);
    s.estimator_us = q.real(10);
    s.render_us = q.real(11);
    s.missed_deadline = q.integer(12) != 0;
    out.push_back(s);
  }
  return out;
}

std::vector<TelemetryArrival> SessionReader::telemetry(PassId pass) const {
  sql::Statement q(*db_,
                   "SELECT arrival_t_s, sender_time_s, alpha_deg, q_deg_s, theta_deg FROM telemetry "
                   "WHERE pass_id = ? ORDER BY id");
  q.bind(1, pass);
  std::vector<TelemetryArrival> out;
  while (q.step()) out.push_back({q.real(0), q.real(1), q.real(2), q.real(3), q.real(4)});
  return out;
}

std::vector<PassSummary> SessionReader::pass_summary() const {
  sql::Statement q(*db_,
                   "SELECT pass_id, test_point, kind, tau_d_ms, tau_d_true_ms, compensation, rp, \"group\", task, "
                   "pior, chr, rmste_deg, rmsde_deg, pct_desired, pct_adequate, comment, point FROM pass_summary "
                   "ORDER BY pass_id");
  std::vector<PassSummary> out;
  while (q.step()) {
    PassSummary s;
    s.pass_id = q.integer(0);
    s.test_point = static_cast<int>(q.integer(1));
    s.kind = parse_point_kind("pass_summary.kind", q.text(2));
    s.tau_d_ms = q.real(3);
    s.tau_d_true_ms = q.optional_real(4);
    s.compensation = q.text(5);
    s.rp = static_cast<int>(q.integer(6));
    s.group = q.text(7);
    s.task = parse_task("pass_summary.task", q.text(8));
    s.pior = static_cast<int>(q.integer(9));
    s.chr = static_cast<int>(q.integer(10));
    s.rmste_deg = q.optional_real(11);
    s.rmsde_deg = q.optional_real(12);
    s.pct_desired = q.optional_real(13);
    s.pct_adequate = q.optional_real(14);
    s.comment = q.text(15);
    s.point = q.text(16);
    out.push_back(std::move(s));
  }
  return out;
}

void require_pass(const SessionReader& reader, PassId pass) {
  bool known = false;
  std::string ids;
  for (const auto& p : reader.passes()) {
    known = known || p.id == pass;
    ids += (ids.empty() ? "" : ", ") + std::to_string(p.id);
  }
  if (!known)
    throw InputError("pass", std::to_string(pass),
                     "no such pass in the session (its passes: " + (ids.empty() ? std::string("none") : ids) + ")");
}

std::unique_ptr<SessionReader> open_session_reader(const std::string& db_path) {
  try {
    auto reader = std::make_unique<SessionReader>(db_path);
    if (reader->sessions().empty())
      throw InputError("db", db_path, "not a reckon session database: it holds no session");
    return reader;
  } catch (const RecordError& e) {
    // SessionReader's own words when it recognised the file ("not a reckon
    // session database (PRAGMA application_id = 0)", "schema version 2..."),
    // SQLite's otherwise.
    const std::string& d = e.detail();
    if (d.rfind("not a reckon", 0) == 0 || d.rfind("schema version", 0) == 0) throw InputError("db", db_path, d);
    if (e.sqlite_code() == SQLITE_CORRUPT) throw InputError("db", db_path, "damaged: " + d);
    throw InputError("db", db_path, "not a reckon session database: " + d);
  }
}

}  // namespace reckon::record
