// The OCM pilot's remnant and the OCM task's forcing: sampled white noise
// with the variance its intensity implies at the stick period, the
// Butterworth command with its analytic statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "sim/forcing.h"
#include "sim/monte_carlo.h"
#include "sim/ocm_pilot.h"
#include "test_ocm_model.h"

namespace reckon::sim {
namespace {

TEST(Remnant, SampleVarianceIsIntensityOverStickPeriod) {
  const auto m = testing::small_ocm_model();
  const double dt = 1.0 / 120, sigma_c = 0.02;  // command RMS, rad
  OcmPilotDynamics p(m, dt, dt, sigma_c, true);
  p.reset(7);
  const int n = 200000;
  double s[3] = {0, 0, 0}, ss[3] = {0, 0, 0}, cross01 = 0;
  for (int k = 0; k < n; ++k) {
    p.step(0.01 * std::sin(0.001 * k));
    const double* v = p.last_noise();
    for (int i = 0; i < 3; ++i) {
      s[i] += v[i];
      ss[i] += v[i] * v[i];
    }
    cross01 += v[0] * v[1];
  }
  const double V[3] = {m->observation_noise[0], m->observation_noise[1], m->motor_noise};
  for (int i = 0; i < 3; ++i) {
    const double mean = s[i] / n, var = ss[i] / n - mean * mean;
    const double expected = V[i] * sigma_c * sigma_c / dt;
    // The variance estimate of n normal samples has relative SE sqrt(2/n) = 0.32 %.
    EXPECT_NEAR(var / expected, 1.0, 4 * std::sqrt(2.0 / n)) << "channel " << i;
    EXPECT_NEAR(mean, 0.0, 4 * std::sqrt(expected / n)) << "channel " << i;
  }
  // Independent channels: correlation within 4/sqrt(n).
  const double corr = cross01 / n / std::sqrt(V[0] * V[1]) / (sigma_c * sigma_c / dt);
  EXPECT_LT(std::abs(corr), 4 / std::sqrt(static_cast<double>(n)));
  EXPECT_DOUBLE_EQ(p.sigma_e(), std::sqrt(V[0] * sigma_c * sigma_c / dt));
}

TEST(Remnant, SameSeedSameStickAndNoRemnantIsSilent) {
  const auto m = testing::small_ocm_model();
  const double dt = 1.0 / 120;
  OcmPilotDynamics a(m, dt, dt, 0.02, true), b(m, dt, dt, 0.02, true), quiet(m, dt, dt, 0.02, false);
  a.reset(3);
  b.reset(3);
  quiet.reset(3);
  double diff = 0, moved = 0, quiet_max = 0;
  for (int k = 0; k < 2000; ++k) {
    const double ua = a.step(0.0), ub = b.step(0.0), uq = quiet.step(0.0);
    diff = std::max(diff, std::abs(ua - ub));
    moved = std::max(moved, std::abs(ua));
    quiet_max = std::max(quiet_max, std::abs(uq));
  }
  EXPECT_EQ(diff, 0.0);          // bit for bit
  EXPECT_GT(moved, 1e-4);        // the remnant moves the stick on a zero error
  EXPECT_EQ(quiet_max, 0.0);     // without it a zero error gives a zero stick
  b.reset(4);
  double other = 0;
  a.reset(3);
  for (int k = 0; k < 200; ++k) other = std::max(other, std::abs(a.step(0.0) - b.step(0.0)));
  EXPECT_GT(other, 0.0);  // another seed, another remnant
}

TEST(Remnant, BadOptionsNameTheField) {
  const auto m = testing::small_ocm_model();
  auto field = [&](double window, double rms) {
    try {
      OcmPilotDynamics p(m, 1.0 / 120, window, rms, true);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(field(1.0 / 240, 0.02), "pilot.rate_window_s");  // shorter than a stick period: not clamped
  EXPECT_EQ(field(1.0 / 30, 0.0), "pilot.command_rms_deg");
  EXPECT_EQ(field(1.0 / 30, 0.02), "(no error)");
  auto bad = std::make_shared<lti::KalmanPredictorRegulator>(*m);
  bad->L = lti::Matrix::Zero(3, 1);
  EXPECT_THROW(OcmPilotDynamics(bad, 1.0 / 120, 1.0 / 30, 0.02, true), InputError);
}

TEST(Forcing, ButterworthCommandHasAnalyticStatistics) {
  // c = w^2/(s^2 + sqrt2 w s + w^2) n: var sigma^2 at every sample, and
  // E[c(t) c(t + h)] = sigma^2 e^{-zeta w h}(cos w_d h + zeta/sqrt(1 - zeta^2) sin w_d h),
  // zeta = 1/sqrt2, w_d = w/sqrt2 (the filter's impulse-response identity
  // for the stationary state with var c_dot = w^2 sigma^2, cov(c, c_dot) = 0).
  const double w = 1.3, sigma = 0.05, dt = 1.0 / 120;
  const int runs = 40000, lag = 30;
  double s0 = 0, sl = 0, sx = 0, s_late = 0;
  for (int r = 0; r < runs; ++r) {
    DiscreteForcing f(w, sigma, dt);
    Rng rng(static_cast<std::uint64_t>(1000 + r));
    f.reset(rng);
    const double c0 = f.next(rng);
    double cl = 0;
    for (int k = 1; k <= lag; ++k) cl = f.next(rng);
    for (int k = lag + 1; k < 400; ++k) f.next(rng);
    const double c_late = f.next(rng);
    s0 += c0 * c0;
    sl += cl * cl;
    sx += c0 * cl;
    s_late += c_late * c_late;
  }
  const double v = sigma * sigma, tol = 4 * std::sqrt(2.0 / runs);
  EXPECT_NEAR(s0 / runs / v, 1.0, tol);
  EXPECT_NEAR(sl / runs / v, 1.0, tol);
  EXPECT_NEAR(s_late / runs / v, 1.0, tol);
  const double z = 1 / std::sqrt(2.0), wd = w * std::sqrt(1 - z * z), h = lag * dt;
  const double rho = std::exp(-z * w * h) * (std::cos(wd * h) + z / std::sqrt(1 - z * z) * std::sin(wd * h));
  // SE of a sample covariance of correlated normals: sqrt((1 + rho^2)/n) v.
  EXPECT_NEAR(sx / runs / v, rho, 4 * std::sqrt((1 + rho * rho) / runs));
}

TEST(Remnant, OcmRunsBitIdenticalWithAndWithoutThreads) {
  // The remnant and the forcing come from the run's own streams.
  std::vector<PointSpec> pts;
  for (int p = 0; p < 2; ++p) {
    PointSpec ps;
    ps.point_id = static_cast<std::uint64_t>(p);
    LoopConfig& c = ps.config;
    c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
    c.task = ocm_forcing_task(0.02, 1.0, 10.0);
    c.pilot.kind = PilotKind::ocm;
    c.pilot.ocm = testing::small_ocm_model();
    c.pilot.command_rms_rad = 0.02;
    c.pilot.rate_window_s = 1.0 / 30;
    c.delays.additional_s = 0.033 * p;
    pts.push_back(ps);
  }
  const auto a = run_points(pts, 4, 5, 1);
  const auto b = run_points(pts, 4, 5, 2);
  for (std::size_t p = 0; p < pts.size(); ++p)
    for (std::size_t r = 0; r < 4; ++r) {
      EXPECT_EQ(a[p].runs[r].metrics.rmste_rad, b[p].runs[r].metrics.rmste_rad);
      EXPECT_EQ(a[p].runs[r].metrics.rmsde_rad, b[p].runs[r].metrics.rmsde_rad);
    }
  EXPECT_NE(a[0].runs[0].metrics.rmsde_rad, a[0].runs[1].metrics.rmsde_rad);
}

}  // namespace
}  // namespace reckon::sim
