// record_sample() and record_telemetry() allocate nothing on the calling
// thread (a thread-local count of operator new, so the writer thread's own
// allocations are not mixed in).
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "record/session_recorder.h"
#include "temp_dir.h"

namespace {
thread_local long long t_allocs = 0;
}

void* operator new(std::size_t n) {
  ++t_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace reckon::record {
namespace {

TEST(RecordAlloc, RecordingAFrameAllocatesNothing) {
  testing::TempDir dir;
  RecorderOptions o;
  o.commit_interval_s = 0.05;  // the writer drains while we record
  SessionRecorder rec(dir.file("s.db"), o);
  Session s;
  rec.begin_session(s);
  rec.add_pilot({1, 1500, PilotRole::pilot});
  TestPoint p;
  p.number = 1111;
  p.planned_order = 1;
  rec.add_test_point(p);
  const auto pass = rec.begin_pass(1111, 1);
  Sample f;
  const long long before = t_allocs;
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    f.t_s = i / 60.0;
    f.theta_T_deg = i * 1e-3;
    accepted += rec.record_sample(pass, f) ? 1 : 0;
    accepted += rec.record_telemetry(pass, {f.t_s, f.t_s, 0, 0, 0}) ? 1 : 0;
  }
  EXPECT_EQ(t_allocs - before, 0);
  EXPECT_EQ(accepted, 40000);
  // The guard sees an allocation when there is one.
  const long long probe = t_allocs;
  auto* leak = new int(3);
  EXPECT_EQ(t_allocs - probe, 1);
  delete leak;
  rec.flush();
  EXPECT_EQ(rec.status().committed_samples, 20000);
}

}  // namespace
}  // namespace reckon::record
