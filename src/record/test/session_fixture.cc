// Writes a small station session through SessionRecorder, as a station would,
// for the command-line tests of `reckon record ...` and `reckon stats --db`
// (tests/cli/record_contracts.py), which read it back with Python's own
// sqlite3 as the independent reader:
//   two pilots (a pilot and a flight-test engineer), four test points,
//   seven passes: four complete and rated, one rated then voided, one
//   complete and unrated, one left open by a "crash" and marked incomplete
//   by resume(); every pass has frames and telemetry arrivals.
//   record_session_fixture DB
#include <cmath>
#include <cstdio>

#include "record/session_recorder.h"

using namespace reckon::record;

namespace {

void fly(SessionRecorder& rec, PassId pass, int frames) {
  for (int i = 0; i < frames; ++i) {
    Sample s;
    s.t_s = i / 30.0;
    s.theta_T_deg = 5.0 * std::sin(0.1 * i + static_cast<double>(pass));
    s.theta_D_deg = 4.9 * std::sin(0.1 * i - 0.2);
    s.theta_pred_deg = 5.1 * std::sin(0.1 * i);
    s.theta_pred_display_deg = 5.05 * std::sin(0.1 * i);
    s.stick = -0.3 * std::cos(0.07 * i);
    s.measured_latency_s = 0.15;
    if (!rec.record_sample(pass, s)) std::abort();
    for (int k = 0; k < 4; ++k) {
      const double t = (4 * i + k) / 120.0;
      if (!rec.record_telemetry(pass, {t, 100.0 + t, 1.0, 0.5 * k, 0.25 * i})) std::abort();
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: record_session_fixture DB\n");
    return 2;
  }
  try {
    {
      SessionRecorder rec(argv[1]);
      Session s;
      s.started_unix_s = 938563200.5;
      s.seed = 20000317;
      s.station_version = "record_session_fixture";
      s.settings_json = R"({"rate_hz": 30})";
      s.label = "fixture, with \"quotes\"";
      rec.begin_session(s);
      rec.add_pilot({1, 2500, PilotRole::pilot});
      rec.add_pilot({4, 350.5, PilotRole::flight_test_engineer});
      const auto point = [&](int number, double delay_s, const char* comp, Task task, int order, PointKind kind) {
        TestPoint p;
        p.number = number;
        p.added_delay_s = delay_s;
        p.compensation = comp;
        p.task = task;
        p.planned_order = order;
        p.kind = kind;
        rec.add_test_point(p);
      };
      point(1111, 0.033, "none", Task::t1A, 1, PointKind::warmup);
      point(1112, 0.133, "predictor:delay=0.133", Task::t1A, 2, PointKind::matrix);
      point(1141, 0.033, "none", Task::t2A, 1, PointKind::warmup);
      point(1142, 0.133, "predictor:delay=0.133", Task::t2A, 2, PointKind::matrix);
      const auto pass = [&](int point_number, int rp, int frames, PassMetrics m, int chr, int pior,
                            const char* comment) {
        const PassId id = rec.begin_pass(point_number, rp, 938563300.0 + 100.0 * point_number);
        fly(rec, id, frames);
        rec.end_pass(id, m, 938563345.0 + 100.0 * point_number);
        if (chr > 0) rec.add_rating({id, chr, pior, comment, 938563350.0 + 100.0 * point_number});
        return id;
      };
      pass(1111, 1, 40, {0.2134, 1.0625, 1.25, 91.5, 99.25}, 3, 1, "tight, predictable");
      pass(1112, 1, 45, {0.3141, 2.4375, 2.75, 60.125, 90.5}, 5, 3, "some bobble, \"moderate\" compensation");
      pass(1141, 4, 50, {0.2155, 1.3125, 1.5, 85.0, 98.0}, 4, 2, "ok");
      const PassId voided = pass(1142, 4, 20, {0.3302, 4.0, 4.5, 30.0, 70.0}, 9, 5, "stick came loose");
      rec.void_pass(voided, "the stick came loose");
      pass(1142, 4, 55, {0.3298, 2.875, 3.0625, 55.5, 88.0}, 6, 3, "PIO tendency, line, comma");
      pass(1111, 1, 42, {0.2101, 1.125, 1.375, 90.0, 99.0}, 0, 0, "");  // complete, never rated
      // The station dies during this pass: its frames are committed, it stays open.
      const PassId open = rec.begin_pass(1112, 1, 938564000.0);
      fly(rec, open, 30);
      rec.flush();
    }
    SessionRecorder again(argv[1]);
    again.resume();  // marks the open pass incomplete
  } catch (const std::exception& e) {
    std::fprintf(stderr, "record_session_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
