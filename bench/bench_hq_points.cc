// Google Benchmark of one point of each handling-qualities criterion
// (issue 15 item 3): Bandwidth, Neal-Smith and the OCM on a catalogue
// aircraft with 0.1 s added. Only the criteria's public calls, unchanged
// since before issue 15, so the same file builds against that tree for a
// side-by-side run (bench/hq_points_against.sh). Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include "airframe/catalogue.h"
#include "hq/bandwidth.h"
#include "hq/neal_smith.h"
#include "hq/ocm.h"

namespace {
using namespace reckon;

lti::StateSpace plant(const char* name) { return airframe::load_catalogue_aircraft(name).pilot_model(); }

void BM_BandwidthPoint(benchmark::State& state) {
  const lti::DelayedSystem sys(plant("utility-uav"), 0.1);
  for (auto _ : state) benchmark::DoNotOptimize(hq::bandwidth(sys));
}
BENCHMARK(BM_BandwidthPoint)->Unit(benchmark::kMicrosecond);

void BM_NealSmithPoint(benchmark::State& state) {
  const lti::DelayedSystem sys(plant("vra-105"), 0.1);
  for (auto _ : state) benchmark::DoNotOptimize(hq::neal_smith(sys));
}
BENCHMARK(BM_NealSmithPoint)->Unit(benchmark::kMillisecond);

void BM_OcmPoint(benchmark::State& state) {
  const lti::DelayedSystem sys(plant("vra-105"), 0.1);
  for (auto _ : state) benchmark::DoNotOptimize(hq::ocm(sys));
}
BENCHMARK(BM_OcmPoint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
