-- The schema of version 1 session databases (reckon before issue 14), kept
-- verbatim so that the upgrade to version 2 is tested on a real version 1 file.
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
  number INTEGER NOT NULL CHECK (number BETWEEN 1000 AND 9999),
  added_delay_s REAL NOT NULL CHECK (added_delay_s >= 0),
  compensation TEXT NOT NULL,
  compensated_delay_s REAL CHECK (compensated_delay_s >= 0),
  task TEXT NOT NULL CHECK (task IN ('1A', '1B', '2A', '2B')),
  planned_order INTEGER NOT NULL CHECK (planned_order >= 1),
  kind TEXT NOT NULL CHECK (kind IN ('matrix', 'warmup', 'worst_case', 'reset', 'buildup')),
  perturbation_json TEXT NOT NULL CHECK (json_valid(perturbation_json)),
  UNIQUE (session_id, number)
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
SELECT p.id AS pass_id, tp.number AS test_point, tp.kind AS kind,
       p.planned_delay_s * 1000.0 AS tau_d_ms, p.achieved_delay_s * 1000.0 AS tau_d_true_ms,
       tp.compensation AS compensation, pl.number AS rp,
       CASE pl.role WHEN 'pilot' THEN 'Pilot' ELSE 'FTE' END AS "group",
       tp.task AS task, r.pio AS pior, r.cooper_harper AS chr,
       p.rmste_deg AS rmste_deg, p.rmsde_deg AS rmsde_deg,
       p.percent_desired AS pct_desired, p.percent_adequate AS pct_adequate, r.comment AS comment
FROM pass p JOIN test_point tp ON tp.id = p.test_point_id JOIN pilot pl ON pl.id = p.pilot_id
     JOIN rating r ON r.pass_id = p.id
WHERE p.status = 'complete';
