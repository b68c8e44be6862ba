// Google Benchmark of the handling-qualities criteria (issue 15 item 3): a
// 41-delay Bandwidth sweep and the frequency-response evaluation the
// criteria's walks repeat (the Hessenberg factorisation against lti's dense
// solve); one point of each criterion is in bench_hq_points.cc. Results:
// docs/performance.md.
#include <benchmark/benchmark.h>

#include "airframe/catalogue.h"
#include "hq/bandwidth.h"
#include "hq/factored_response.h"

namespace {
using namespace reckon;

lti::StateSpace plant(const char* name) { return airframe::load_catalogue_aircraft(name).pilot_model(); }

void BM_ResponseDense(benchmark::State& state) {
  const lti::DelayedSystem sys(plant("f8-dfbw-landing"), 0.1);
  double w = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sys.response(w));
    w = w < 100 ? w * 1.001 : 1.0;
  }
}
BENCHMARK(BM_ResponseDense);

void BM_ResponseFactored(benchmark::State& state) {
  const hq::FactoredResponse g(lti::DelayedSystem(plant("f8-dfbw-landing"), 0.1));
  double w = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(g(w));
    w = w < 100 ? w * 1.001 : 1.0;
  }
}
BENCHMARK(BM_ResponseFactored);

// 41 delays 0:0.01:0.4 through one hq::BandwidthSweep (one factorisation
// and one walk, what `reckon hq bandwidth --delays` runs), and the same
// delays as 41 separate hq::bandwidth calls.
void BM_BandwidthSweep41(benchmark::State& state) {
  const lti::StateSpace p = plant("vra-105");
  for (auto _ : state) {
    const hq::BandwidthSweep sweep{lti::DelayedSystem(p)};
    for (int k = 0; k <= 40; ++k) benchmark::DoNotOptimize(sweep.at(0.01 * k));
  }
  state.SetItemsProcessed(state.iterations() * 41);
}
BENCHMARK(BM_BandwidthSweep41)->Unit(benchmark::kMicrosecond);

void BM_BandwidthSeparate41(benchmark::State& state) {
  const lti::StateSpace p = plant("vra-105");
  for (auto _ : state)
    for (int k = 0; k <= 40; ++k) benchmark::DoNotOptimize(hq::bandwidth(lti::DelayedSystem(p, 0.01 * k)));
  state.SetItemsProcessed(state.iterations() * 41);
}
BENCHMARK(BM_BandwidthSeparate41)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
