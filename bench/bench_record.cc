// The recorder's two costs (docs/record.md, Benchmarks): record_sample() on
// the real-time thread, and how many frames per second the writer commits.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "record/session_recorder.h"

namespace {

using namespace reckon::record;

struct Db {
  std::filesystem::path dir;
  Db() {
    std::string t = (std::filesystem::temp_directory_path() / "reckon-bench-record-XXXXXX").string();
    if (!mkdtemp(t.data())) std::abort();
    dir = t;
  }
  ~Db() { std::filesystem::remove_all(dir); }
  std::string file() const { return (dir / "s.db").string(); }
};

PassId begin(SessionRecorder& rec) {
  rec.begin_session(Session{});
  rec.add_pilot({1, 1500, PilotRole::pilot});
  TestPoint p;
  p.number = 1111;
  p.planned_order = 1;
  rec.add_test_point(p);
  return rec.begin_pass(1111, 1);
}

Sample frame(int i) {
  Sample s;
  s.t_s = i / 60.0;
  s.theta_T_deg = 0.01 * i;
  s.theta_D_deg = -0.01 * i;
  s.theta_pred_deg = 0.02 * i;
  s.stick = 1e-4 * i;
  s.measured_latency_s = 0.15;
  return s;
}

// Calling-thread cost of one frame, with the writer committing every 0.25 s
// beside it; batches of 4096 so the ring never fills.
void BM_RecordSample(benchmark::State& state) {
  Db db;
  RecorderOptions o;
  o.sample_capacity = 1 << 16;
  SessionRecorder rec(db.file(), o);
  const auto pass = begin(rec);
  int i = 0;
  for (auto _ : state) {
    for (int k = 0; k < 4096; ++k, ++i) benchmark::DoNotOptimize(rec.record_sample(pass, frame(i)));
    state.PauseTiming();
    rec.flush();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * 4096);
}
BENCHMARK(BM_RecordSample)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Writer throughput: commit a backlog of N frames in one transaction.
void BM_WriterCommit(benchmark::State& state) {
  Db db;
  RecorderOptions o;
  o.sample_capacity = 1 << 16;
  o.commit_interval_s = 1.0;
  o.durability = state.range(1) ? Durability::full : Durability::normal;
  SessionRecorder rec(db.file(), o);
  const auto pass = begin(rec);
  const int n = static_cast<int>(state.range(0));
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < n; ++k, ++i) benchmark::DoNotOptimize(rec.record_sample(pass, frame(i)));
    state.ResumeTiming();
    rec.flush();
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetLabel(state.range(1) ? "synchronous=FULL" : "synchronous=NORMAL");
}
// 8 frames: one 0.25 s commit at 30 Hz; 15: at 60 Hz; 16384: a backlog.
BENCHMARK(BM_WriterCommit)
    ->Args({8, 1})
    ->Args({8, 0})
    ->Args({15, 1})
    ->Args({16384, 1})
    ->Args({16384, 0})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
