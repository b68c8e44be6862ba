// Monte Carlo throughput of the sim engine (issue 5 item 8): the full loop
// (45 s synthetic task at 120 Hz stick: crossover pilot, plant with eq. 5.1
// turbulence, 1 - cos gust, sensor noise, dead zone and limits, Kalman
// predictor with turbulence states at 30 Hz, uplink/downlink/frame delay
// lines) in runs per second, on one thread and on all cores; and the same
// loop made linear (Pade delays, no nonlinearity, continuous) simulated with
// GNU Octave's lsim side by side, when octave is on the PATH
// (RECKON_BENCH_OCTAVE=0 skips it). Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <thread>

#include "airframe/catalogue.h"
#include "lti/blas_threads.h"
#include "lti/connect.h"
#include "lti/discretise.h"
#include "lti/pade.h"
#include "lti/transfer_function.h"
#include "compensate/kalman_predictor.h"
#include "lti/matrix_exponential.h"
#include "sim/experiment.h"
#include "sim/monte_carlo.h"

namespace {

using namespace reckon;

sim::LoopConfig full_loop(bool compensated) {
  sim::LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.task = sim::load_named_task("mil1797a-1a");
  c.pilot.kind = sim::PilotKind::crossover;
  c.pilot.omega_c_rad_s = 1.5;
  c.pilot.delay_s = 0.25;
  c.pilot = sim::resolve_pilot(c.pilot, c.aircraft.pilot_model());
  c.delays.additional_s = 0.1;
  c.turbulence.kind = sim::TurbulenceKind::von_karman_5_1;
  c.turbulence.sigma_w_m_s = 0.3048;
  c.gust.peak_m_s = 4 * 0.3048;
  c.gust.start_s = 20;
  c.plant.noise_alpha_rad = c.plant.noise_q_rad_s = c.plant.noise_theta_rad = 0.003;
  if (compensated)
    c.compensator = sim::make_compensator_hook("kalman:measure=theta,deadband=on", c.aircraft, {});
  return c;
}

void BM_FullLoopOneCore(benchmark::State& state) {
  sim::Simulation s(full_loop(state.range(0) != 0));
  std::uint64_t k = 0;
  double acc = 0;
  for (auto _ : state) {
    acc += s.run(sim::derive_seed(1, 0, k++)).metrics.rmste_rad;
    benchmark::DoNotOptimize(acc);
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(state.range(0) ? "Kalman predictor (theta)" : "uncompensated");
}
BENCHMARK(BM_FullLoopOneCore)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_FullLoopThreads(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  std::vector<sim::PointSpec> pts{{0, full_loop(true)}};
  const int runs = 400;
  for (auto _ : state) {
    auto r = sim::run_points(pts, runs, 1, threads);
    benchmark::DoNotOptimize(r);
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * runs, benchmark::Counter::kIsRate);
  state.counters["threads"] = threads;
}
BENCHMARK(BM_FullLoopThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The linear closed loop: pilot (crossover form, Pade(2) delay) -> Pade(2)
// of the loop delay -> aircraft, unity feedback on theta, with the eq. 5.1
// turbulence filter driven by noise as a second input; Kalman predictor left
// out (it is the same linear algebra). Inputs [theta_T, turbulence noise].
lti::StateSpace linear_loop(const sim::LoopConfig& c) {
  sim::Pilot pilot(c.pilot, 1.0 / 120);
  lti::StateSpace yp = pilot.linear();
  yp.set_delay_s(0.0);
  const lti::StateSpace pd = lti::to_state_space(lti::pade(c.pilot.delay_s, 2));
  const lti::StateSpace sd = lti::to_state_space(lti::pade(c.delays.total_s(30), 2));
  lti::StateSpace yc = c.aircraft.pilot_model();
  yc.set_delay_s(0.0);
  const lti::StateSpace fwd = lti::series(lti::series(lti::series(pd, yp), sd), yc);
  const lti::StateSpace cl = lti::feedback(fwd, lti::gain(lti::Matrix::Identity(1, 1)), -1);
  const lti::StateSpace turb = sim::turbulence_filter(c.turbulence, c.aircraft.flight_condition.airspeed_m_s);
  // Block-diagonal: closed loop and turbulence, outputs summed (gust as an
  // output disturbance keeps the state count; enough for a speed test).
  const int n1 = cl.n_states(), n2 = turb.n_states();
  lti::Matrix A = lti::Matrix::Zero(n1 + n2, n1 + n2), B = lti::Matrix::Zero(n1 + n2, 2), C(1, n1 + n2),
              D = lti::Matrix::Zero(1, 2);
  A.topLeftCorner(n1, n1) = cl.A();
  A.bottomRightCorner(n2, n2) = turb.A();
  B.block(0, 0, n1, 1) = cl.B();
  B.block(n1, 1, n2, 1) = turb.B();
  C << cl.C(), turb.C();
  D(0, 0) = cl.D()(0, 0);
  return {A, B, C, D};
}

// The same 45 s at 120 Hz stepped by reckon (ZOH, fixed-size types).
void BM_LinearLoopZoh(benchmark::State& state) {
  const lti::StateSpace sys = linear_loop(full_loop(false));
  const lti::DiscreteStateSpace d = lti::c2d_zoh(sys, 1.0 / 120);
  using M = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 16, 16>;
  using V = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 16, 1>;
  const M Ad = d.Ad;
  const V b0 = d.Bd.col(0), b1 = d.Bd.col(1), c = d.Cd.row(0).transpose();
  sim::Rng rng(1);
  for (auto _ : state) {
    V x = V::Zero(Ad.rows()), t(Ad.rows());
    double acc = 0;
    for (int k = 0; k < 5400; ++k) {
      acc += c.dot(x);
      t.noalias() = Ad * x;
      t.noalias() += b0 * 0.01 + b1 * rng.normal();
      x = t;
    }
    benchmark::DoNotOptimize(acc);
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["states"] = static_cast<double>(sys.n_states());
}
BENCHMARK(BM_LinearLoopZoh)->Unit(benchmark::kMicrosecond);

// A run-time horizon change of the Section 5.5 Kalman predictor (issue 7
// item 8): the exact table evaluation (compensate/horizon_gains.h) against
// recomputing phi, Gamma by Van Loan at the new horizon (what building a
// predictor for that delay costs; it allocates).
void BM_HorizonChange(benchmark::State& state) {
  const airframe::Aircraft ac = airframe::load_catalogue_aircraft("utility-uav");
  compensate::KalmanPredictorOptions o;
  o.variant = compensate::KalmanVariant::alpha_q_theta_kalman;
  o.delay_s = 0.25;
  const auto p = std::get<compensate::ObserverPredictor>(compensate::make_section55_predictor(ac, o));
  compensate::DiscreteObserverPredictor d(p, 1.0 / 30);
  d.allow_horizon_changes(1.0);
  double tau = 0.1;
  for (auto _ : state) {
    tau = tau > 0.4 ? 0.1 : tau + 0.000713;
    d.set_horizon_s(tau);
    benchmark::DoNotOptimize(d.K_gamma());
  }
  state.counters["states"] = static_cast<double>(p.model().n_states());
}
BENCHMARK(BM_HorizonChange);

void BM_HorizonVanLoan(benchmark::State& state) {
  const airframe::Aircraft ac = airframe::load_catalogue_aircraft("utility-uav");
  compensate::KalmanPredictorOptions o;
  o.variant = compensate::KalmanVariant::alpha_q_theta_kalman;
  const auto p = std::get<compensate::ObserverPredictor>(compensate::make_section55_predictor(ac, o));
  const lti::Matrix K = p.predictor().K();
  double tau = 0.1;
  for (auto _ : state) {
    tau = tau > 0.4 ? 0.1 : tau + 0.000713;
    const lti::DelayIntegral v = lti::van_loan(p.model().A(), p.model().B(), tau);
    benchmark::DoNotOptimize((K * v.gamma)(0, 0));
  }
}
BENCHMARK(BM_HorizonVanLoan);

void octave_side_by_side() {
  const char* env = std::getenv("RECKON_BENCH_OCTAVE");
  if (env && std::string(env) == "0") return;
  if (std::system("command -v octave >/dev/null 2>&1") != 0) {
    std::printf("octave not found: no lsim comparison\n");
    return;
  }
  const lti::StateSpace sys = linear_loop(full_loop(false));
  const auto dir = std::filesystem::temp_directory_path() / "reckon_bench_sim";
  std::filesystem::create_directories(dir);
  const auto script = dir / "lsim_bench.m";
  std::ofstream m(script);
  m.precision(17);
  auto mat = [&](const char* name, const lti::Matrix& X) {
    m << name << " = [";
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      for (Eigen::Index j = 0; j < X.cols(); ++j) m << X(i, j) << " ";
      m << ";";
    }
    m << "];\n";
  };
  mat("A", sys.A());
  mat("B", sys.B());
  mat("C", sys.C());
  mat("D", sys.D());
  m << "pkg load control;\nsys = ss(A, B, C, D);\nt = (0:5400)'/120;\nrandn('seed', 1);\n"
       "u = [0.01*ones(size(t)), randn(size(t))];\ny = lsim(sys, u, t);\nn = 20; tic;\n"
       "for k = 1:n, y = lsim(sys, u, t); end\ns = toc;\n"
       "printf('octave lsim: %d states, 45 s at 120 Hz: %.1f runs/s\\n', rows(A), n/s);\n";
  m.close();
  std::printf("running GNU Octave lsim on the same %d-state linear loop ...\n", sys.n_states());
  std::fflush(stdout);
  const std::string cmd = "octave --no-gui --quiet --eval \"run('" + script.string() + "')\" 2>&1";
  if (std::system(cmd.c_str()) != 0) std::printf("octave failed (is the control package installed?)\n");
}

}  // namespace

int main(int argc, char** argv) {
  // Without this, OpenBLAS's spinning pool takes the second core from
  // BM_FullLoopThreads (lti/blas_threads.h).
  reckon::lti::use_single_threaded_blas();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  octave_side_by_side();
  return 0;
}
