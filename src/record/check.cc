#include "record/check.h"

#include "common/error.h"
#include "record/session_reader.h"
#include "record/sqlite.h"

namespace reckon::record {

SessionCheck check_session(const std::string& db_path) {
  // The same refusals as every other reader (missing, not SQLite, not ours).
  const auto reader = open_session_reader(db_path);
  SessionCheck c;
  c.db_path = db_path;
  c.schema_version = reader->schema_version();

  sql::Connection db(db_path, SQLITE_OPEN_READONLY);
  {
    sql::Statement q(db, "PRAGMA integrity_check(100)");
    while (q.step()) c.integrity.push_back(q.text(0));
  }
  if (!c.ok()) return c;

  // Per pass, the committed rows: what a kill -9 left (docs/record.md,
  // "Crash safety").
  sql::Statement q(db,
                   "SELECT p.id, tp.number, pl.number, p.status, "
                   "EXISTS (SELECT 1 FROM rating r WHERE r.pass_id = p.id), "
                   "(SELECT count(*) FROM sample s WHERE s.pass_id = p.id), "
                   "(SELECT max(t_s) FROM sample s WHERE s.pass_id = p.id), "
                   "(SELECT count(*) FROM telemetry t WHERE t.pass_id = p.id), "
                   "(SELECT max(arrival_t_s) FROM telemetry t WHERE t.pass_id = p.id) "
                   "FROM pass p JOIN test_point tp ON tp.id = p.test_point_id "
                   "JOIN pilot pl ON pl.id = p.pilot_id ORDER BY p.id");
  while (q.step()) {
    PassCheck p;
    p.id = q.integer(0);
    p.test_point = static_cast<int>(q.integer(1));
    p.pilot = static_cast<int>(q.integer(2));
    p.status = parse_pass_status("pass.status", q.text(3));
    p.rated = q.integer(4) != 0;
    p.samples = q.integer(5);
    p.last_sample_t_s = q.optional_real(6);
    p.telemetry = q.integer(7);
    p.last_telemetry_t_s = q.optional_real(8);
    c.samples += p.samples;
    c.telemetry += p.telemetry;
    c.passes.push_back(p);
  }
  return c;
}

}  // namespace reckon::record
