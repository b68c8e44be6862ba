// The program the crash test kills: opens (or resumes) a session database,
// begins a pass and records a frame every millisecond, forever, its t_s the
// pass clock as a station's is. After each frame is handed to the recorder it
// writes the frame's number and t_s (int64, double) to stdout, so the parent
// knows exactly what was handed over, and when, at the moment it kills it.
//   record_crash_child DB
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <thread>

#include "common/error.h"
#include "record/session_recorder.h"

using namespace reckon::record;

// Frame i's values; the test recomputes them to check every row.
Sample crash_frame(std::int64_t i, double t_s) {
  Sample s;
  s.t_s = t_s;
  s.theta_T_deg = static_cast<double>(i % 997) * 0.01;
  s.theta_D_deg = std::sin(static_cast<double>(i));
  s.stick = static_cast<double>(i) * 1e-6;
  s.measured_latency_s = 0.15;
  return s;
}

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    SessionRecorder rec(argv[1]);
    if (rec.holds_session()) {
      rec.resume();
    } else {
      Session s;
      s.station_version = "record_crash_child";
      rec.begin_session(s);
    }
    try {
      rec.add_pilot({1, 1500, PilotRole::pilot});
      TestPoint p;
      p.number = 1111;
      p.planned_order = 1;
      rec.add_test_point(p);
    } catch (const reckon::InputError&) {
      // Already there from an earlier run.
    }
    const auto pass = rec.begin_pass(1111, 1);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::int64_t i = 0;; ++i) {
      const double t_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!rec.record_sample(pass, crash_frame(i, t_s))) return 3;
      if (!rec.record_telemetry(pass, {t_s, static_cast<double>(i), 1, 2, 3})) return 3;
      struct {
        std::int64_t i;
        double t_s;
      } marker{i, t_s};
      static_assert(sizeof marker == 16);
      if (::write(1, &marker, sizeof marker) != sizeof marker) return 4;
      std::this_thread::sleep_until(t0 + std::chrono::microseconds(1000 * (i + 1)));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "record_crash_child: %s\n", e.what());
    return 1;
  }
}
