// A version 1 session database (written before test points had labels) is
// upgraded in place by the first recorder that opens it: its rows are kept,
// its points get their numbers as labels, and a reader refuses it until then.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "record/schema.h"
#include "record/session_reader.h"
#include "record/session_recorder.h"
#include "record/sqlite.h"
#include "temp_dir.h"

namespace reckon::record {
namespace {

std::string v1_schema() {
  std::ifstream in(RECKON_SCHEMA_V1_SQL);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A v1 file as the station of issue 13 left it: one rated complete pass of
// point 1214 and one open pass (the station was killed) of point 1215.
void write_v1_file(const std::string& path) {
  sql::Connection db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.exec(v1_schema());
  db.exec(
      "INSERT INTO schema_version VALUES (1, 938563200, 'reckon-station (v1)');"
      "INSERT INTO session VALUES (1, 938563200, 7, 'reckon-station (v1)', '{}', 'v1');"
      "INSERT INTO pilot VALUES (1, 1, 1, 1500, 'pilot');"
      "INSERT INTO test_point VALUES (1, 1, 1214, 0.1, 'none', NULL, '2A', 4, 'matrix', '{}');"
      "INSERT INTO test_point VALUES (2, 1, 1215, 0.2, 'none', NULL, '1A', 5, 'matrix', '{}');"
      "INSERT INTO pass VALUES (1, 1, 1, 1, 938563300, 938563345, 'complete', 0.1, 0.1, 2.5, 1.5, 30, 55, '');"
      "INSERT INTO rating VALUES (1, 1, 8, 4, 'hard', 938563350);"
      "INSERT INTO pass VALUES (2, 1, 2, 1, 938563400, NULL, 'open', 0.2, NULL, NULL, NULL, NULL, NULL, '');"
      "INSERT INTO sample (pass_id, t_s, theta_T_deg, theta_D_deg, theta_pred_deg, theta_pred_display_deg, stick,"
      " elevator_deg, q_deg_s, alpha_deg, measured_latency_s, estimator_us, render_us, missed_deadline)"
      " VALUES (2, 1.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);");
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  db.exec("PRAGMA user_version = 1");
}

TEST(SchemaUpgrade, VersionOneIsUpgradedInPlaceKeepingEveryRow) {
  testing::TempDir dir;
  const std::string path = dir.file("v1.db");
  write_v1_file(path);
  // A reader cannot upgrade (it opens read-only): it says what will.
  try {
    SessionReader r(path);
    ADD_FAILURE() << "a version 1 file was read";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("opening it for writing upgrades it"), std::string::npos) << e.what();
  }
  {
    SessionRecorder rec(path);
    const ResumeReport rep = rec.resume();
    EXPECT_EQ(rep.session.seed, 7u);
    EXPECT_EQ(rep.marked_incomplete, std::vector<PassId>{2});
    EXPECT_EQ(rep.complete_passes, 1);
    // The old points are found by number and by label; new unnumbered ones fit.
    TestPoint reset;
    reset.kind = PointKind::reset;
    reset.label = "121R1";
    reset.pilot_number = 1;
    reset.added_delay_s = 0.0333;
    reset.planned_order = 6;
    rec.add_test_point(reset);
    const PassId p = rec.begin_pass(std::string("121R1"), 1);
    rec.end_pass(p, PassMetrics{0.0333, 1.0, 1.0, 50, 80});
  }
  SessionReader r(path);
  EXPECT_EQ(r.schema_version(), kSchemaVersion);
  const auto points = r.test_points();
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].number, 1214);
  EXPECT_EQ(points[0].label, "1214");
  EXPECT_EQ(points[0].pilot_number, 0);
  EXPECT_EQ(points[1].label, "1215");
  EXPECT_EQ(points[2].number, 0);
  EXPECT_EQ(points[2].label, "121R1");
  const auto passes = r.passes();
  ASSERT_EQ(passes.size(), 3u);
  EXPECT_EQ(passes[0].test_point_label, "1214");
  EXPECT_EQ(passes[1].status, PassStatus::incomplete);
  EXPECT_EQ(passes[2].test_point_label, "121R1");
  EXPECT_EQ(passes[2].test_point_number, 0);
  const auto summary = r.pass_summary();
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].test_point, 1214);
  EXPECT_EQ(summary[0].point, "1214");
  EXPECT_EQ(summary[0].chr, 8);
  EXPECT_EQ(r.samples(2).size(), 1u);
  sql::Connection db(path, SQLITE_OPEN_READONLY);
  EXPECT_EQ(db.query_int("SELECT count(*) FROM schema_version"), 2);
  sql::Statement fk(db, "PRAGMA foreign_key_check");
  EXPECT_FALSE(fk.step()) << "a foreign key is broken after the upgrade";
}

TEST(SchemaUpgrade, MatrixPointsMustBeNumberedOthersLabelled) {
  TestPoint p;
  p.kind = PointKind::matrix;
  p.label = "x";
  p.planned_order = 1;
  try {
    p.validate();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "test_point.number");
  }
  p.kind = PointKind::warmup;
  p.label = "";
  try {
    p.validate();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "test_point.label");
  }
  p.label = "121W";
  EXPECT_NO_THROW(p.validate());
}

}  // namespace
}  // namespace reckon::record
