// SessionRecorder and SessionReader: every field round-trips, the writer
// commits on its own within its interval, the rules of a session hold.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "common/error.h"
#include "record/schema.h"
#include "record/session_reader.h"
#include "record/session_recorder.h"
#include "record/sqlite.h"
#include "temp_dir.h"

namespace reckon::record {
namespace {

using testing::TempDir;

// A sample whose every field is a distinct function of i (no two alike).
Sample sample_at(int i) {
  Sample s;
  s.t_s = i / 30.0;
  s.theta_T_deg = 5.0 * std::sin(0.1 * i);
  s.theta_D_deg = 4.9 * std::sin(0.1 * i - 0.2);
  s.theta_pred_deg = 5.1 * std::sin(0.1 * i + 0.05);
  s.theta_pred_display_deg = 5.05 * std::sin(0.1 * i + 0.03);
  s.stick = -0.3 * std::cos(0.07 * i);
  s.elevator_deg = -2.5 * std::cos(0.07 * i - 0.1);
  s.q_deg_s = 3.3 * std::cos(0.1 * i);
  s.alpha_deg = 1.0 + 0.01 * i;
  s.measured_latency_s = 0.150 + 1e-4 * (i % 7);
  s.estimator_us = 1.25 + i % 3;
  s.render_us = 800.5 + i % 11;
  s.missed_deadline = i % 13 == 0;
  return s;
}

void expect_same(const Sample& a, const Sample& b) {
  // Doubles go through SQLite REAL (IEEE binary64) unchanged: exact.
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.theta_T_deg, b.theta_T_deg);
  EXPECT_EQ(a.theta_D_deg, b.theta_D_deg);
  EXPECT_EQ(a.theta_pred_deg, b.theta_pred_deg);
  EXPECT_EQ(a.theta_pred_display_deg, b.theta_pred_display_deg);
  EXPECT_EQ(a.stick, b.stick);
  EXPECT_EQ(a.elevator_deg, b.elevator_deg);
  EXPECT_EQ(a.q_deg_s, b.q_deg_s);
  EXPECT_EQ(a.alpha_deg, b.alpha_deg);
  EXPECT_EQ(a.measured_latency_s, b.measured_latency_s);
  EXPECT_EQ(a.estimator_us, b.estimator_us);
  EXPECT_EQ(a.render_us, b.render_us);
  EXPECT_EQ(a.missed_deadline, b.missed_deadline);
}

Session session() {
  Session s;
  s.started_unix_s = 938563200.25;  // 1999-09-29, the first day of Table F.3
  s.seed = 9223372036854775807ULL;  // 2^63 - 1, the largest allowed
  s.station_version = "reckon-station 0.1.0 (test)";
  s.settings_json = R"({"display_hz":30,"fov_deg":37})";
  s.label = "objective 1";
  return s;
}

TestPoint point(int number, double delay_s, Task task, int order) {
  TestPoint p;
  p.number = number;
  p.added_delay_s = delay_s;
  p.task = task;
  p.planned_order = order;
  return p;
}

TEST(Recorder, EveryFieldRoundTrips) {
  TempDir dir;
  const auto path = dir.file("s.db");
  const Session s0 = session();
  const Pilot p1{1, 1500, PilotRole::pilot}, p4{4, 65, PilotRole::flight_test_engineer};
  TestPoint tp1 = point(1214, 0.1, Task::t2A, 4);
  TestPoint tp2 = point(3121, 0.1, Task::t2B, 1);
  tp2.compensation = "state:horizon=0.1";
  tp2.compensated_delay_s = 0.067;  // Table D.5, RP 1: tau_comp 67 ms for tau_true 100 ms
  tp2.kind = PointKind::reset;
  tp2.perturbation_json = R"({"Cm_alpha":-0.2,"Cm_q":-0.2,"Cm_de":0.2})";
  const PassMetrics m{0.0864, 2.2455, 1.75, 31.25, 55.5};  // Table F.3, 100 ms, RP 1
  PassId pass = 0;
  {
    SessionRecorder rec(path);
    EXPECT_FALSE(rec.holds_session());
    EXPECT_EQ(rec.begin_session(s0), 1);
    rec.add_pilot(p1);
    rec.add_pilot(p4);
    rec.add_test_point(tp1);
    rec.add_test_point(tp2);
    pass = rec.begin_pass(1214, 1, 938563300.5);
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(rec.record_sample(pass, sample_at(i)));
    for (int i = 0; i < 50; ++i)
      ASSERT_TRUE(rec.record_telemetry(pass, {i / 130.0, 12.0 + i / 130.0 + 1e-3, 0.5 * i, -0.25 * i, 0.125 * i}));
    rec.end_pass(pass, m, 938563345.75);
    rec.add_rating({pass, 8, 4, "Oscillations in large captures; \"ugh\".", 938563400.0});
    Event e;
    e.pass = pass;
    e.t_s = 12.5;
    e.time_unix_s = 938563312.0;
    e.kind = "note";
    e.text = "pilot reports a bobble";
    rec.add_event(e);
    const auto st = rec.status();
    EXPECT_EQ(st.committed_samples, 200);
    EXPECT_EQ(st.committed_telemetry, 50);
    EXPECT_EQ(st.queued_samples, 0u);
    EXPECT_TRUE(st.writing);
  }
  SessionReader r(path);
  EXPECT_EQ(r.schema_version(), kSchemaVersion);
  const auto sessions = r.sessions();
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0].started_unix_s, s0.started_unix_s);
  EXPECT_EQ(sessions[0].seed, s0.seed);
  EXPECT_EQ(sessions[0].station_version, s0.station_version);
  EXPECT_EQ(sessions[0].settings_json, s0.settings_json);
  EXPECT_EQ(sessions[0].label, s0.label);

  const auto pilots = r.pilots();
  ASSERT_EQ(pilots.size(), 2u);
  EXPECT_EQ(pilots[0].number, 1);
  EXPECT_EQ(pilots[0].experience_hours, 1500);
  EXPECT_EQ(pilots[0].role, PilotRole::pilot);
  EXPECT_EQ(pilots[1].number, 4);
  EXPECT_EQ(pilots[1].experience_hours, 65);
  EXPECT_EQ(pilots[1].role, PilotRole::flight_test_engineer);

  const auto points = r.test_points();
  ASSERT_EQ(points.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& want = k == 0 ? tp1 : tp2;
    EXPECT_EQ(points[k].number, want.number);
    EXPECT_EQ(points[k].added_delay_s, want.added_delay_s);
    EXPECT_EQ(points[k].compensation, want.compensation);
    EXPECT_EQ(points[k].compensated_delay_s, want.compensated_delay_s);
    EXPECT_EQ(points[k].task, want.task);
    EXPECT_EQ(points[k].planned_order, want.planned_order);
    EXPECT_EQ(points[k].kind, want.kind);
    EXPECT_EQ(points[k].perturbation_json, want.perturbation_json);
  }

  const auto passes = r.passes();
  ASSERT_EQ(passes.size(), 1u);
  EXPECT_EQ(passes[0].id, pass);
  EXPECT_EQ(passes[0].test_point_number, 1214);
  EXPECT_EQ(passes[0].pilot_number, 1);
  EXPECT_EQ(passes[0].start_unix_s, 938563300.5);
  EXPECT_EQ(passes[0].end_unix_s, 938563345.75);
  EXPECT_EQ(passes[0].status, PassStatus::complete);
  EXPECT_EQ(passes[0].planned_delay_s, 0.1);  // copied from the point
  ASSERT_TRUE(passes[0].metrics);
  EXPECT_EQ(passes[0].metrics->achieved_delay_s, m.achieved_delay_s);
  EXPECT_EQ(passes[0].metrics->rmste_deg, m.rmste_deg);
  EXPECT_EQ(passes[0].metrics->rmsde_deg, m.rmsde_deg);
  EXPECT_EQ(passes[0].metrics->percent_desired, m.percent_desired);
  EXPECT_EQ(passes[0].metrics->percent_adequate, m.percent_adequate);

  const auto samples = r.samples(pass);
  ASSERT_EQ(samples.size(), 200u);
  for (int i = 0; i < 200; ++i) expect_same(samples[static_cast<std::size_t>(i)], sample_at(i));
  const auto tel = r.telemetry(pass);
  ASSERT_EQ(tel.size(), 50u);
  EXPECT_EQ(tel[49].arrival_t_s, 49 / 130.0);
  EXPECT_EQ(tel[49].sender_time_s, 12.0 + 49 / 130.0 + 1e-3);
  EXPECT_EQ(tel[49].alpha_deg, 24.5);
  EXPECT_EQ(tel[49].q_deg_s, -12.25);
  EXPECT_EQ(tel[49].theta_deg, 6.125);

  const auto ratings = r.ratings();
  ASSERT_EQ(ratings.size(), 1u);
  EXPECT_EQ(ratings[0].pass, pass);
  EXPECT_EQ(ratings[0].cooper_harper, 8);
  EXPECT_EQ(ratings[0].pio, 4);
  EXPECT_EQ(ratings[0].comment, "Oscillations in large captures; \"ugh\".");
  EXPECT_EQ(ratings[0].rated_unix_s, 938563400.0);

  const auto events = r.events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].pass, pass);
  EXPECT_EQ(events[0].t_s, 12.5);
  EXPECT_EQ(events[0].time_unix_s, 938563312.0);
  EXPECT_EQ(events[0].kind, "note");
  EXPECT_EQ(events[0].text, "pilot reports a bobble");
}

TEST(Recorder, PassSummaryViewReadsLikeTableF3) {
  TempDir dir;
  const auto path = dir.file("s.db");
  {
    SessionRecorder rec(path);
    rec.begin_session(session());
    rec.add_pilot({5, 0, PilotRole::flight_test_engineer});
    rec.add_test_point(point(1251, 0.2, Task::t1A, 6));
    const auto pass = rec.begin_pass(1251, 5);
    rec.end_pass(pass, {0.1895, 4.6077, 3.0, 10, 20});
    rec.add_rating({pass, 7, 4, "", 0});
  }
  sql::Connection db(path, SQLITE_OPEN_READONLY);
  sql::Statement q(db, "SELECT tau_d_ms, tau_d_true_ms, rp, \"group\", task, pior, chr, rmste_deg FROM pass_summary");
  ASSERT_TRUE(q.step());
  // Table F.3's row: 200, 189.5, RP 5, 1A, PIOR 4, CHR 7, RMSTE 4.6077.
  EXPECT_NEAR(q.real(0), 200.0, 1e-9);
  EXPECT_NEAR(q.real(1), 189.5, 1e-9);
  EXPECT_EQ(q.integer(2), 5);
  EXPECT_EQ(q.text(3), "FTE");
  EXPECT_EQ(q.text(4), "1A");
  EXPECT_EQ(q.integer(5), 4);
  EXPECT_EQ(q.integer(6), 7);
  EXPECT_EQ(q.real(7), 4.6077);
  EXPECT_FALSE(q.step());
}

TEST(Recorder, WriterCommitsWithinItsIntervalWithoutFlush) {
  TempDir dir;
  const auto path = dir.file("s.db");
  RecorderOptions o;
  o.commit_interval_s = 0.1;
  SessionRecorder rec(path, o);
  rec.begin_session(session());
  rec.add_pilot({1, 1500, PilotRole::pilot});
  rec.add_test_point(point(1111, 0.033, Task::t1A, 1));
  const auto pass = rec.begin_pass(1111, 1);
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(rec.record_sample(pass, sample_at(i)));
  // Another connection (as another process would) sees them once committed.
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t seen = 0;
  while (seen < 30 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    seen = SessionReader(path).samples(pass).size();
  }
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(seen, 30u);
  EXPECT_LT(waited_s, 1.0) << "a commit every 0.1 s should show the rows well within 1 s";
}

TEST(Recorder, DatabaseIsWalAndVersioned) {
  TempDir dir;
  const auto path = dir.file("s.db");
  {
    SessionRecorder rec(path);
    sql::Connection db(path, SQLITE_OPEN_READONLY);
    sql::Statement jm(db, "PRAGMA journal_mode");
    ASSERT_TRUE(jm.step());
    EXPECT_EQ(jm.text(0), "wal");
    EXPECT_EQ(db.query_int("PRAGMA user_version"), kSchemaVersion);
    EXPECT_EQ(db.query_int("PRAGMA application_id"), kApplicationId);
    EXPECT_EQ(db.query_int("SELECT max(version) FROM schema_version"), kSchemaVersion);
  }
  // A file from a newer reckon is refused, by the recorder and the reader.
  {
    sql::Connection db(path, SQLITE_OPEN_READWRITE);
    db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion + 1));
  }
  try {
    SessionRecorder rec(path);
    ADD_FAILURE() << "a file of a newer schema was opened";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version " + std::to_string(kSchemaVersion + 1)), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(SessionReader{path}, RecordError);
  // Another application's SQLite file is not taken for a session.
  const auto other = dir.file("other.db");
  {
    sql::Connection db(other, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    db.exec("CREATE TABLE t (x)");
  }
  try {
    SessionRecorder rec(other);
    ADD_FAILURE();
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("not a reckon session database"), std::string::npos) << e.what();
  }
}

TEST(Recorder, SessionRulesAreInputErrors) {
  TempDir dir;
  SessionRecorder rec(dir.file("s.db"));
  EXPECT_THROW(rec.add_pilot({1, 0, PilotRole::pilot}), InputError);  // no session yet
  rec.begin_session(session());
  EXPECT_THROW(rec.begin_session(session()), InputError);  // one session per file
  rec.add_pilot({1, 1500, PilotRole::pilot});
  try {
    rec.add_pilot({1, 2400, PilotRole::pilot});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pilot.number");
  }
  rec.add_test_point(point(1111, 0.033, Task::t1A, 1));
  try {
    rec.add_test_point(point(1111, 0.066, Task::t2B, 2));
    ADD_FAILURE() << "duplicate test point accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "test_point.number");
    EXPECT_EQ(e.value(), "1111");
  }
  try {
    rec.begin_pass(1112, 1);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pass.test_point_number");
  }
  EXPECT_THROW(rec.begin_pass(1111, 2), InputError);  // no RP 2
  const auto pass = rec.begin_pass(1111, 1);
  EXPECT_THROW(rec.begin_pass(1111, 1), InputError);  // one open pass at a time
  ASSERT_TRUE(rec.record_sample(pass, sample_at(10)));
  try {
    (void)rec.record_sample(pass, sample_at(9));  // back in time
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sample.t_s");
  }
  Sample bad = sample_at(11);
  bad.theta_D_deg = std::nan("");
  EXPECT_THROW((void)rec.record_sample(pass, bad), InputError);
  EXPECT_THROW((void)rec.record_sample(pass + 1, sample_at(12)), InputError);  // not the open pass
  EXPECT_THROW(rec.add_rating({pass, 5, 3, "", 0}), InputError);               // still open: not rated yet
  rec.end_pass(pass, {0.02, 1, 1, 10, 20});
  EXPECT_THROW((void)rec.record_sample(pass, sample_at(13)), InputError);  // ended
  EXPECT_THROW(rec.add_rating({pass, 11, 3, "", 0}), InputError);
  rec.add_rating({pass, 5, 3, "", 0});
  EXPECT_THROW(rec.add_rating({pass, 5, 3, "", 0}), InputError);  // rated once
  EXPECT_THROW(rec.void_pass(pass, ""), InputError);
  rec.void_pass(pass, "tone in the headset");
  EXPECT_THROW(rec.void_pass(pass, "again"), InputError);
  rec.flush();
  SessionReader r(dir.file("s.db"));
  ASSERT_EQ(r.passes().size(), 1u);
  EXPECT_EQ(r.passes()[0].status, PassStatus::voided);
  EXPECT_EQ(r.passes()[0].void_reason, "tone in the headset");
  EXPECT_EQ(r.samples(pass).size(), 1u);  // only the one good frame
}

TEST(Recorder, FullQueueRefusesAndCountsAndSaysSo) {
  TempDir dir;
  const auto path = dir.file("s.db");
  RecorderOptions o;
  o.sample_capacity = 64;
  o.commit_interval_s = 1.0;  // the writer will not drain during the burst
  {
    SessionRecorder rec(path, o);
    rec.begin_session(session());
    rec.add_pilot({1, 1500, PilotRole::pilot});
    rec.add_test_point(point(1111, 0.033, Task::t1A, 1));
    const auto pass = rec.begin_pass(1111, 1);
    int accepted = 0;
    for (int i = 0; i < 100; ++i) accepted += rec.record_sample(pass, sample_at(i)) ? 1 : 0;
    EXPECT_EQ(accepted, 64);
    EXPECT_EQ(rec.status().dropped_samples, 36);
    rec.end_pass(pass, {0.02, 1, 1, 10, 20});
  }
  SessionReader r(path);
  EXPECT_EQ(r.samples(1).size(), 64u);
  const auto events = r.events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "dropped_rows");
  EXPECT_EQ(events[0].text.substr(0, 3), "36 ");
}

TEST(Recorder, ResumeMarksTheOpenPassIncompleteAndAppends) {
  TempDir dir;
  const auto path = dir.file("s.db");
  PassId first = 0;
  {
    SessionRecorder rec(path);
    rec.begin_session(session());
    rec.add_pilot({1, 1500, PilotRole::pilot});
    rec.add_test_point(point(1111, 0.033, Task::t1A, 1));
    first = rec.begin_pass(1111, 1, 1000.0);
    for (int i = 0; i <= 90; ++i) ASSERT_TRUE(rec.record_sample(first, sample_at(i)));
    rec.flush();
    // Destroyed with the pass open, as a station that stops mid-pass.
  }
  SessionRecorder rec(path);
  EXPECT_TRUE(rec.holds_session());
  EXPECT_FALSE(rec.has_session());
  const auto report = rec.resume();
  EXPECT_EQ(report.session.id, 1);
  EXPECT_EQ(report.session.label, "objective 1");
  ASSERT_EQ(report.marked_incomplete.size(), 1u);
  EXPECT_EQ(report.marked_incomplete[0], first);
  EXPECT_EQ(report.complete_passes, 0);
  EXPECT_THROW(rec.add_test_point(point(1111, 0.033, Task::t1A, 1)), InputError);  // still there
  const auto second = rec.begin_pass(1111, 1);                                     // flown again
  EXPECT_GT(second, first);
  ASSERT_TRUE(rec.record_sample(second, sample_at(0)));
  rec.end_pass(second, {0.02, 1, 1, 10, 20});
  SessionReader r(path);
  const auto passes = r.passes();
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].status, PassStatus::incomplete);
  // Ended at its last sample: 1000 s + 90/30 s.
  EXPECT_NEAR(*passes[0].end_unix_s, 1003.0, 1e-9);
  EXPECT_FALSE(passes[0].metrics);
  EXPECT_EQ(passes[1].status, PassStatus::complete);
  EXPECT_EQ(r.samples(first).size(), 91u);
  EXPECT_EQ(r.sessions().size(), 1u);
}

}  // namespace
}  // namespace reckon::record
