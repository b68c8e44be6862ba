// Google Benchmark of the lti core (issue 2 item 6): a 1000-point frequency
// response, expm and the Van Loan block exponential for n = 2..8, and the
// continuous Riccati equation for n = 2..8. Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "lti/frequency_response.h"
#include "lti/matrix_exponential.h"
#include "lti/riccati.h"

namespace {
using reckon::lti::Matrix;

// A stable random n-state system (seeded, so every run measures the same one).
reckon::lti::StateSpace random_system(int n) {
  std::mt19937 rng(1234 + n);
  std::normal_distribution<double> N(0.0, 1.0);
  Matrix A(n, n), B(n, 1), C(1, n), D = Matrix::Zero(1, 1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = N(rng);
    B(i, 0) = N(rng);
    C(0, i) = N(rng);
  }
  const double shift = Eigen::EigenSolver<Matrix>(A).eigenvalues().real().maxCoeff() + 0.5;
  A -= shift * Matrix::Identity(n, n);
  return {A, B, C, D, 0.183};
}

void BM_Bode1000(benchmark::State& state) {
  const auto sys = random_system(static_cast<int>(state.range(0)));
  std::vector<double> w(1000);
  for (int k = 0; k < 1000; ++k) w[k] = std::pow(10.0, -2 + 4.0 * k / 999);
  for (auto _ : state) benchmark::DoNotOptimize(reckon::lti::bode(sys, w, 0.1));
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_Bode1000)->Arg(3)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_Expm(benchmark::State& state) {
  const auto sys = random_system(static_cast<int>(state.range(0)));
  const Matrix M = sys.A() * 0.2;
  for (auto _ : state) benchmark::DoNotOptimize(reckon::lti::expm(M));
}
BENCHMARK(BM_Expm)->DenseRange(2, 8, 1)->Unit(benchmark::kMicrosecond);

void BM_VanLoan(benchmark::State& state) {
  const auto sys = random_system(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(reckon::lti::van_loan(sys.A(), sys.B(), 0.2));
}
BENCHMARK(BM_VanLoan)->DenseRange(2, 8, 1)->Unit(benchmark::kMicrosecond);

void BM_Care(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto sys = random_system(n);
  const Matrix Q = Matrix::Identity(n, n), R = Matrix::Identity(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(reckon::lti::care(sys.A(), sys.B(), Q, R));
}
BENCHMARK(BM_Care)->DenseRange(2, 8, 1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
