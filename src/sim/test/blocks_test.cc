// Delay lines, turbulence, pilot, task files, metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/error.h"
#include "lti/frequency_response.h"
#include "sim/delay_line.h"
#include "sim/metrics.h"
#include "sim/pilot.h"
#include "sim/random.h"
#include "sim/task.h"
#include "sim/turbulence.h"

namespace reckon::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(DelayLine, DelayedRampIsExact) {
  const double dt = 1.0 / 130.0, delay = 0.2337;
  DelayLine line(dt, delay + dt);
  for (int k = 0; k < 500; ++k) {
    const double t = k * dt;
    line.push(3.0 * t - 1.0);
    const double got = line.value_at(t - delay);
    const double want = t - delay < 0 ? 0.0 : 3.0 * (t - delay) - 1.0;
    if (t - delay >= 0) EXPECT_NEAR(got, want, 1e-12) << "k=" << k;
    else EXPECT_EQ(got, 0.0);
  }
}

TEST(DelayLine, HoldModeReturnsLatestSampleAtOrBefore) {
  const double dt = 0.01;
  DelayLine line(dt, 0.1, 0.0, 0.0, DelayInterpolation::hold);
  for (int k = 0; k < 50; ++k) line.push(k);
  EXPECT_EQ(line.value_at(0.49 - 0.055), 43.0);  // t = 0.435 -> sample 43
  EXPECT_EQ(line.value_at(0.49 - 0.05), 44.0);
}

TEST(DelayLine, BadArgumentsNameTheField) {
  EXPECT_THROW(DelayLine(0.0, 0.1), InputError);
  try {
    DelayLine(0.01, -1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "delay_s");
  }
}

TEST(FrameDelay, NFramesLater) {
  FrameDelay f(frames_for_delay(0.1, 1.0 / 30));
  EXPECT_EQ(f.frames(), 3);
  std::vector<double> out;
  for (int k = 1; k <= 6; ++k) out.push_back(f.step(k));
  EXPECT_EQ(out, (std::vector<double>{0, 0, 0, 1, 2, 3}));
  EXPECT_EQ(frames_for_delay(0.033, 1.0 / 30), 1);
  EXPECT_EQ(frames_for_delay(0.166, 1.0 / 30), 5);
  EXPECT_EQ(frames_for_delay(0.200, 1.0 / 30), 6);
}

TEST(Random, ReproducibleAndNormal) {
  Rng a(derive_seed(7, 1, 2)), b(derive_seed(7, 1, 2)), c(derive_seed(7, 1, 3));
  EXPECT_EQ(a.next_u64(), b.next_u64());
  EXPECT_NE(a.next_u64(), c.next_u64());
  Rng r(42);
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
  // Tails (the ziggurat's base strip): P(|x| > 3) = 0.0026998, P(|x| > 3.5) = 4.653e-4.
  int over3 = 0, over35 = 0;
  for (int i = 0; i < 2000000; ++i) {
    const double x = std::abs(r.normal());
    over3 += x > 3.0;
    over35 += x > 3.5;
  }
  EXPECT_NEAR(over3 / 2e6, 0.0026998, 0.0002);
  EXPECT_NEAR(over35 / 2e6, 4.653e-4, 0.00006);
}

TEST(Turbulence, Eq51FilterHasThesisPolesAndZeros) {
  TurbulenceSpec spec;
  spec.kind = TurbulenceKind::von_karman_5_1;
  spec.sigma_w_m_s = 1.0;
  spec.scale_length_m = 500 * 0.3048;
  const double V = 69.7 * 0.3048;
  const lti::StateSpace f = turbulence_filter(spec, V);
  const Eigen::VectorXcd p = f.A().eigenvalues();
  std::vector<double> poles;
  for (int i = 0; i < p.size(); ++i) poles.push_back(-p(i).real() * 500 / 69.7);
  std::sort(poles.begin(), poles.end());
  EXPECT_NEAR(poles[0], 0.4801, 5e-4);
  EXPECT_NEAR(poles[1], 1.2148, 5e-4);
  EXPECT_NEAR(poles[2], 11.1407, 5e-3);
  // Thesis case: gain constant 0.4651 sigma (criteria.md 4.3): high-frequency
  // |H| ~ 0.4651 sigma / w (in the filter's own units).
  const double w = 1e4;
  EXPECT_NEAR(std::abs(lti::freq_response(f, w)) * w / spec.sigma_w_m_s, 0.4651, 2e-3);
}

TEST(Turbulence, VarianceMatchesAnalyticAndSigma) {
  for (TurbulenceKind kind : {TurbulenceKind::von_karman_5_1, TurbulenceKind::dryden}) {
    TurbulenceSpec spec;
    spec.kind = kind;
    spec.sigma_w_m_s = 1.5;
    spec.scale_length_m = 152.4;
    const double V = 21.24;
    const double analytic = turbulence_variance(spec, V);
    // The filters are normalised to sigma^2: Dryden exactly; the rational
    // eq. 5.1 approximation of von Karman gives 0.9623 sigma^2 (it falls
    // below the true spectrum at high frequency).
    if (kind == TurbulenceKind::dryden) EXPECT_NEAR(analytic / (1.5 * 1.5), 1.0, 1e-9);
    else EXPECT_NEAR(analytic / (1.5 * 1.5), 0.9623, 1e-4);
    // Sample variance of the exact discrete stepping: average over runs.
    DiscreteTurbulence d(spec, V, 1.0 / 120);
    double s2 = 0;
    long long n = 0;
    for (int run = 0; run < 40; ++run) {
      Rng rng(derive_seed(3, static_cast<std::uint64_t>(run)));
      d.reset(rng);
      for (int k = 0; k < 20000; ++k) {
        const double w = d.output();
        s2 += w * w;
        ++n;
        d.advance(rng);
      }
    }
    EXPECT_NEAR(s2 / static_cast<double>(n) / analytic, 1.0, 0.05) << to_string(kind);
  }
}

TEST(Turbulence, BadSpecNamesField) {
  TurbulenceSpec s;
  s.kind = TurbulenceKind::dryden;
  s.sigma_w_m_s = -1;
  try {
    s.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "turbulence.sigma_w");
  }
  EXPECT_THROW(turbulence_kind_from_string("turbulence.model", "karman"), InputError);
}

TEST(Gust, OneMinusCosine) {
  GustSpec g;
  g.peak_m_s = 1.2192;
  g.start_s = 2.0;
  g.omega_rad_s = 3.5;
  EXPECT_EQ(g.value(1.0), 0.0);
  EXPECT_NEAR(g.value(2.0 + std::numbers::pi / 3.5), 1.2192, 1e-12);
  EXPECT_NEAR(g.value(2.0 + 2 * std::numbers::pi / 3.5 + 0.1), 0.0, 1e-12);
  g.shape = GustShape::ramp;
  EXPECT_NEAR(g.value(10.0), 1.2192, 1e-12);
}

TEST(Pilot, NealSmithPilotMatchesItsTransferFunctionAtLowFrequency) {
  PilotSpec p;
  p.kind = PilotKind::neal_smith;
  p.gain = 2.0;
  p.lead_s = 0.5;
  p.delay_s = 0.25;
  const double dt = 1.0 / 120;
  Pilot pilot(p, dt);
  // Step error: after the delay, output -> gain (DC) ; the first output
  // after the delay is gain * (T1 * 20) * (1 - e^{-20 dt}) ... check DC.
  double y = 0;
  for (int k = 0; k < 600; ++k) y = pilot.step(0.1);
  EXPECT_NEAR(y, 0.2, 1e-9);
  // Delay: nothing before 0.25 s.
  pilot.reset();
  for (int k = 0; k * dt < 0.25 - 1e-9; ++k) EXPECT_EQ(pilot.step(0.1), 0.0) << k;
  EXPECT_EQ(pilot.linear().delay_s(), 0.25);
}

TEST(Pilot, CrossoverPilotGainPutsCrossoverAtOmegaC) {
  // Y_c = 5/(s (s + 2)).
  lti::Matrix A(2, 2), B(2, 1), C(1, 2), D(1, 1);
  A << 0, 1, 0, -2;
  B << 0, 5;
  C << 1, 0;
  D << 0;
  const lti::StateSpace yc(A, B, C, D);
  PilotSpec p;
  p.kind = PilotKind::crossover;
  p.omega_c_rad_s = 2.0;
  p.lead_s = 0.3;
  p.lag_s = 0.0;
  p.neuromuscular_s = 0.1;
  p.delay_s = 0.2;
  const PilotSpec r = resolve_pilot(p, yc);
  const lti::TransferFunction tf = pilot_transfer_function(r, nullptr);
  const std::complex<double> s(0, 2.0);
  EXPECT_NEAR(std::abs(tf.eval(s) * lti::freq_response(yc, 2.0)), 1.0, 1e-12);
}

TEST(Pilot, BadSpecNamesField) {
  PilotSpec p;
  p.gain = -1;
  try {
    p.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pilot.gain");
  }
}

TEST(Task, SyntheticFilesLoadAndAreLabelled) {
  for (const std::string name : {"mil1797a-1a", "mil1797a-1b", "mil1797a-2a", "mil1797a-2b"}) {
    const Task t = load_named_task(name);
    EXPECT_TRUE(t.synthetic) << name;
    EXPECT_NE(t.label.find("SYNTHETIC"), std::string::npos) << name;
    EXPECT_DOUBLE_EQ(t.duration_s(), 45.0) << name;
    EXPECT_FALSE(t.steps().empty());
    for (const auto& s : t.steps()) {
      const double size = std::abs(s.to_rad - s.from_rad) / kDeg;
      EXPECT_GE(size, 1.0 - 1e-9);
      EXPECT_LE(size, 4.0 + 1e-9);
    }
  }
  const Task t = load_named_task("mil1797a-1a");
  EXPECT_NEAR(t.command_at(4.9), 0.0, 1e-15);
  EXPECT_NEAR(t.command_at(5.0), 2 * kDeg, 1e-15);  // the step: later row wins
  EXPECT_NEAR(t.command_at(16.0), 0.0, 1e-15);      // mid-ramp -2 -> 2 over 14..18
}

TEST(Task, BadFilesNameLineAndColumn) {
  const auto dir = std::filesystem::temp_directory_path() / "reckon_sim_task_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / "bad.csv";
  {
    std::ofstream f(p);
    f << "time_s,command_deg,segment\n0,0,hold\n1,abc,hold\n";
  }
  try {
    load_task_file(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bad.csv:3 command_deg");
    EXPECT_EQ(e.value(), "abc");
  }
  {
    std::ofstream f(p);
    f << "time_s,command_deg\n0,0\n2,1\n1,1\n";
  }
  EXPECT_THROW(load_task_file(p), InputError);
  EXPECT_THROW(load_named_task("no-such-task"), InputError);
}

TEST(Metrics, PioDetectorFlagsSustainedOscillationOnly) {
  MetricOptions o;
  const double dt = 1.0 / 120;
  std::vector<double> osc, decay, slow;
  for (int k = 0; k < 1200; ++k) {
    const double t = k * dt;
    osc.push_back(2 * kDeg * std::sin(4.0 * t + 0.1));
    decay.push_back(2 * kDeg * std::exp(-2 * t) * std::sin(4.0 * t + 0.1));
    slow.push_back(3 * kDeg * std::sin(0.5 * t + 0.1));
  }
  EXPECT_TRUE(detect_pio(osc.data(), 1200, dt, o));
  EXPECT_FALSE(detect_pio(decay.data(), 1200, dt, o));
  EXPECT_FALSE(detect_pio(slow.data(), 1200, dt, o));
}

// The half-cycle analysis behind the flag, in closed form: sin(4t + 0.1)
// crosses zero every pi/4 s (0.785 s, a qualifying half-cycle); 10 s hold
// crossings at t = (k pi - 0.1)/4, k = 1..12, so 11 half-cycles between them.
TEST(Metrics, OscillationSummaryCountsHalfCyclesAndGrowth) {
  MetricOptions o;
  const double dt = 1.0 / 120;
  std::vector<double> osc, grow;
  for (int k = 0; k < 1200; ++k) {
    const double t = k * dt;
    osc.push_back(2 * kDeg * std::sin(4.0 * t + 0.1));
    // Peaks grow by e^(0.3 pi/4) = 1.27 per half-cycle, from 1.2 deg.
    grow.push_back(1.2 * kDeg * std::exp(0.3 * t) * std::sin(4.0 * t + 0.1));
  }
  const OscillationSummary s = analyse_oscillation(osc.data(), 1200, dt, o);
  EXPECT_EQ(s.qualifying_half_cycles, 11);
  EXPECT_EQ(s.longest_run, 11);
  EXPECT_EQ(s.longest_growing, 1);  // constant peaks never grow by 5 %
  EXPECT_NEAR(s.largest_peak_rad, 2 * kDeg, 2 * kDeg * 1e-3);
  EXPECT_NEAR(s.oscillating_s, 11 * M_PI / 4, dt);
  EXPECT_TRUE(s.pio(o));
  const OscillationSummary g = analyse_oscillation(grow.data(), 1200, dt, o);
  EXPECT_EQ(g.longest_growing, 11);
  EXPECT_TRUE(g.pio(o));
  EXPECT_EQ(detect_pio(grow.data(), 1200, dt, o), g.pio(o));
}

TEST(Metrics, RmsAndBands) {
  std::vector<double> t, thT, eT, eD, th;
  for (int k = 0; k < 100; ++k) {
    t.push_back(k * 0.01);
    thT.push_back(0);
    eT.push_back(k < 50 ? 0.004 : 0.008);  // half within 5 mil, all within 10 mil
    eD.push_back(0.003);
    th.push_back(0);
  }
  const RunMetrics m = compute_metrics(t, thT, eT, eD, th, {}, MetricOptions{}, 100);
  EXPECT_NEAR(m.rmste_rad, std::sqrt(0.5 * 0.004 * 0.004 + 0.5 * 0.008 * 0.008), 1e-15);
  EXPECT_NEAR(m.rmsde_rad, 0.003, 1e-15);
  EXPECT_DOUBLE_EQ(m.pct_desired, 50.0);
  EXPECT_DOUBLE_EQ(m.pct_adequate, 100.0);
  EXPECT_FALSE(m.pio);
}

}  // namespace
}  // namespace reckon::sim
