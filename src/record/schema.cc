#include "record/schema.h"

#include "record/rows.h"

namespace reckon::record {
namespace {

// Version 2 (version 1 had no test_point.label or .pilot_number, and every
// point had a number). Column units are in the names (docs/record.md); CHECK
// constraints repeat the validate() rules so that a row written by any other
// tool is held to them too.
constexpr const char* kSchemaV2 = R"sql(
CREATE TABLE schema_version (
  version INTEGER PRIMARY KEY,
  applied_unix_s REAL NOT NULL,
  station_version TEXT NOT NULL
);
CREATE TABLE session (
  id INTEGER PRIMARY KEY,
  started_unix_s REAL NOT NULL,
  seed INTEGER NOT NULL CHECK (seed >= 0),
  station_version TEXT NOT NULL,
  settings_json TEXT NOT NULL CHECK (json_valid(settings_json)),
  label TEXT NOT NULL DEFAULT ''
);
CREATE TABLE pilot (
  id INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES session(id),
  number INTEGER NOT NULL CHECK (number BETWEEN 1 AND 9),
  experience_hours REAL NOT NULL CHECK (experience_hours >= 0),
  role TEXT NOT NULL CHECK (role IN ('pilot', 'flight_test_engineer')),
  UNIQUE (session_id, number)
);
CREATE TABLE test_point (
  id INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES session(id),
  number INTEGER CHECK (number BETWEEN 1000 AND 9999),
  label TEXT NOT NULL CHECK (length(label) > 0),
  pilot_number INTEGER CHECK (pilot_number BETWEEN 1 AND 9),
  added_delay_s REAL NOT NULL CHECK (added_delay_s >= 0),
  compensation TEXT NOT NULL,
  compensated_delay_s REAL CHECK (compensated_delay_s >= 0),
  task TEXT NOT NULL CHECK (task IN ('1A', '1B', '2A', '2B')),
  planned_order INTEGER NOT NULL CHECK (planned_order >= 1),
  kind TEXT NOT NULL CHECK (kind IN ('matrix', 'warmup', 'worst_case', 'reset', 'buildup', 'identification')),
  perturbation_json TEXT NOT NULL CHECK (json_valid(perturbation_json)),
  CHECK (number IS NOT NULL OR kind <> 'matrix'),
  UNIQUE (session_id, number),
  UNIQUE (session_id, label)
);
CREATE TABLE pass (
  id INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES session(id),
  test_point_id INTEGER NOT NULL REFERENCES test_point(id),
  pilot_id INTEGER NOT NULL REFERENCES pilot(id),
  start_unix_s REAL NOT NULL,
  end_unix_s REAL,
  status TEXT NOT NULL CHECK (status IN ('open', 'complete', 'incomplete', 'voided')),
  planned_delay_s REAL NOT NULL CHECK (planned_delay_s >= 0),
  achieved_delay_s REAL CHECK (achieved_delay_s >= 0),
  rmste_deg REAL CHECK (rmste_deg >= 0),
  rmsde_deg REAL CHECK (rmsde_deg >= 0),
  percent_desired REAL CHECK (percent_desired BETWEEN 0 AND 100),
  percent_adequate REAL CHECK (percent_adequate BETWEEN 0 AND 100),
  void_reason TEXT NOT NULL DEFAULT ''
);
CREATE INDEX pass_by_point ON pass(test_point_id);
CREATE TABLE sample (
  id INTEGER PRIMARY KEY,
  pass_id INTEGER NOT NULL REFERENCES pass(id),
  t_s REAL NOT NULL,
  theta_T_deg REAL NOT NULL,
  theta_D_deg REAL NOT NULL,
  theta_pred_deg REAL NOT NULL,
  theta_pred_display_deg REAL NOT NULL,
  stick REAL NOT NULL,
  elevator_deg REAL NOT NULL,
  q_deg_s REAL NOT NULL,
  alpha_deg REAL NOT NULL,
  measured_latency_s REAL NOT NULL,
  estimator_us REAL NOT NULL,
  render_us REAL NOT NULL,
  missed_deadline INTEGER NOT NULL CHECK (missed_deadline IN (0, 1))
);
CREATE INDEX sample_by_pass ON sample(pass_id, id);
CREATE TABLE telemetry (
  id INTEGER PRIMARY KEY,
  pass_id INTEGER NOT NULL REFERENCES pass(id),
  arrival_t_s REAL NOT NULL,
  sender_time_s REAL NOT NULL,
  alpha_deg REAL NOT NULL,
  q_deg_s REAL NOT NULL,
  theta_deg REAL NOT NULL
);
CREATE INDEX telemetry_by_pass ON telemetry(pass_id, id);
CREATE TABLE rating (
  id INTEGER PRIMARY KEY,
  pass_id INTEGER NOT NULL UNIQUE REFERENCES pass(id),
  cooper_harper INTEGER NOT NULL CHECK (cooper_harper BETWEEN 1 AND 10),
  pio INTEGER NOT NULL CHECK (pio BETWEEN 1 AND 6),
  comment TEXT NOT NULL DEFAULT '',
  rated_unix_s REAL NOT NULL
);
CREATE TABLE event (
  id INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES session(id),
  pass_id INTEGER REFERENCES pass(id),
  time_unix_s REAL NOT NULL,
  t_s REAL,
  kind TEXT NOT NULL,
  text TEXT NOT NULL DEFAULT ''
);
-- One row per rated, complete pass, with the column names of the thesis's
-- Appendix E/F tables in data/thesis (delays in ms there), so that the
-- statistics read a session as they read those tables.
CREATE VIEW pass_summary AS
SELECT p.id AS pass_id, coalesce(tp.number, 0) AS test_point, tp.label AS point, tp.kind AS kind,
       p.planned_delay_s * 1000.0 AS tau_d_ms, p.achieved_delay_s * 1000.0 AS tau_d_true_ms,
       tp.compensation AS compensation, pl.number AS rp,
       CASE pl.role WHEN 'pilot' THEN 'Pilot' ELSE 'FTE' END AS "group",
       tp.task AS task, r.pio AS pior, r.cooper_harper AS chr,
       p.rmste_deg AS rmste_deg, p.rmsde_deg AS rmsde_deg,
       p.percent_desired AS pct_desired, p.percent_adequate AS pct_adequate, r.comment AS comment
FROM pass p JOIN test_point tp ON tp.id = p.test_point_id JOIN pilot pl ON pl.id = p.pilot_id
     JOIN rating r ON r.pass_id = p.id
WHERE p.status = 'complete';
)sql";

// Version 1 -> 2: test_point rebuilt with a label (its number as text) and an
// empty pilot_number, the view remade on it (SQLite cannot alter a CHECK).
// Run after the view is dropped and test_point_v2 created (test_point_v2_sql).
constexpr const char* kMigrateV1toV2 = R"sql(
INSERT INTO test_point_v2 (id, session_id, number, label, pilot_number, added_delay_s, compensation,
                           compensated_delay_s, task, planned_order, kind, perturbation_json)
  SELECT id, session_id, number, CAST(number AS TEXT), NULL, added_delay_s, compensation,
         compensated_delay_s, task, planned_order, kind, perturbation_json FROM test_point;
DROP TABLE test_point;
ALTER TABLE test_point_v2 RENAME TO test_point;
)sql";

// Version 2's test_point table, named `name`.
std::string test_point_v2_sql(const std::string& name) {
  const std::string all = kSchemaV2;
  const auto from = all.find("CREATE TABLE test_point (");
  const auto to = all.find(");\n", from) + 3;
  std::string t = all.substr(from, to - from);
  return t.replace(t.find("test_point"), 10, name);
}

std::string view_sql() {
  const std::string all = kSchemaV2;
  return all.substr(all.find("CREATE VIEW pass_summary"));
}

bool is_empty(sql::Connection& db) { return db.query_int("SELECT count(*) FROM sqlite_schema") == 0; }

void check_identity(sql::Connection& db) {
  const auto app = db.query_int("PRAGMA application_id");
  if (app != kApplicationId)
    throw RecordError(db.path(), 0,
                      "not a reckon session database (PRAGMA application_id = " + std::to_string(app) + ")");
}

}  // namespace

void create_or_check_schema(sql::Connection& db, const std::string& station_version) {
  if (is_empty(db)) {
    db.exec("BEGIN IMMEDIATE");
    try {
      db.exec(kSchemaV2);
      sql::Statement v(db, "INSERT INTO schema_version VALUES (?, ?, ?)");
      v.bind(1, kSchemaVersion).bind(2, now_unix_s()).bind(3, station_version).run();
      db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
      db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
      db.exec("COMMIT");
    } catch (...) {
      db.rollback_quietly();
      throw;
    }
    return;
  }
  check_identity(db);
  const auto v = db.query_int("PRAGMA user_version");
  if (v == 1) {
    db.exec("BEGIN IMMEDIATE");
    try {
      db.exec("DROP VIEW pass_summary;");
      db.exec(test_point_v2_sql("test_point_v2"));
      db.exec(kMigrateV1toV2);
      db.exec(view_sql());
      sql::Statement sv(db, "INSERT INTO schema_version VALUES (?, ?, ?)");
      sv.bind(1, kSchemaVersion).bind(2, now_unix_s()).bind(3, station_version).run();
      db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
      db.exec("COMMIT");
    } catch (...) {
      db.rollback_quietly();
      throw;
    }
    return;
  }
  if (v != kSchemaVersion)
    throw RecordError(db.path(), 0,
                      "schema version " + std::to_string(v) + ", this build writes version " +
                          std::to_string(kSchemaVersion) + (v > kSchemaVersion ? " (written by a newer reckon)" : ""));
}

void check_schema_readable(sql::Connection& db) {
  if (is_empty(db)) throw RecordError(db.path(), 0, "empty: not a reckon session database");
  check_identity(db);
  const auto v = db.query_int("PRAGMA user_version");
  if (v == 1)
    throw RecordError(db.path(), 0,
                      "schema version 1 (an older reckon): a station or recorder opening it for writing upgrades it "
                      "to version " + std::to_string(kSchemaVersion));
  if (v != kSchemaVersion)
    throw RecordError(db.path(), 0,
                      "schema version " + std::to_string(v) + ", this build reads " + std::to_string(kSchemaVersion));
}

}  // namespace reckon::record
