// Lead/lag (eq. 2.21-2.24, 3.1-3.4) and washout (eq. 4.16-4.17) checks
// against closed forms and the thesis' numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "compensate/display_law.h"
#include "compensate/lead_lag.h"
#include "compensate/washout.h"
#include "lti/frequency_response.h"

namespace rc = reckon::compensate;
namespace lti = reckon::lti;

namespace {
rc::LeadLag crane(double wc, double tau) {
  rc::LeadLagOptions o;
  o.omega_c_rad_s = wc;
  o.delay_s = tau;
  return rc::LeadLag(o);
}
rc::LeadLag fp(double w, double tau) {
  rc::LeadLagOptions o;
  o.method = rc::LeadLagMethod::franklin_powell;
  o.omega_c_rad_s = w;
  o.delay_s = tau;
  return rc::LeadLag(o);
}
double phase_of(const lti::StateSpace& s, double w) { return std::arg(lti::freq_response(s, w)); }
}  // namespace

TEST(Crane, PhaseIsOmegaTauAndGainIsOneAtCrossover) {
  for (double tau : {0.05, 0.1, 0.2}) {
    const rc::LeadLag c = crane(3.5, tau);
    EXPECT_NEAR(c.T_n_s(), 1 / 3.5, 1e-15);
    // From the state-space realisation, not the closed form the design used.
    const auto g = lti::freq_response(c.state_space(), 3.5);
    EXPECT_NEAR(std::arg(g), 3.5 * tau, 1e-12) << tau;
    EXPECT_NEAR(std::abs(g), 1.0, 1e-12) << tau;
  }
  // Hand value for tau = 0.2: T_d = tan(pi/4 - 0.7)/3.5.
  EXPECT_NEAR(crane(3.5, 0.2).T_d_s(), std::tan(std::numbers::pi / 4 - 0.7) / 3.5, 1e-15);
  EXPECT_NEAR(crane(3.5, 0.2).pole_rad_s(), -40.8848, 1e-4);
}

TEST(Crane, AboutPointTwoSecondsIsTheMostOneStageGivesAt3p5) {
  EXPECT_NO_THROW(crane(3.5, 0.2));
  EXPECT_NO_THROW(crane(3.5, 0.21));  // pole at -69.4
  EXPECT_THROW(crane(3.5, 0.22), reckon::InputError);  // pole would be at -227
  EXPECT_THROW(crane(3.5, 0.25), reckon::InputError);  // past 45 deg: right-half-plane pole
  try {
    crane(3.5, 0.22);
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "delay");
    EXPECT_NE(std::string(e.what()).find("pole limit"), std::string::npos);
  }
  rc::LeadLagOptions o;
  o.omega_c_rad_s = 3.5;
  o.delay_s = 0.22;
  o.pole_limit_rad_s = 300;
  EXPECT_NO_THROW(rc::LeadLag{o});
}

TEST(FranklinPowell, MaximumLeadOmegaTauAtOmegaMax) {
  const rc::LeadLag f = fp(3.5, 0.2);
  const double alpha = (1 - std::sin(0.7)) / (1 + std::sin(0.7));
  EXPECT_NEAR(f.T_d_s() / f.T_n_s(), alpha, 1e-14);
  EXPECT_NEAR(phase_of(f.state_space(), 3.5), 0.7, 1e-12);
  // It is the maximum.
  EXPECT_LT(phase_of(f.state_space(), 3.4), 0.7);
  EXPECT_LT(phase_of(f.state_space(), 3.6), 0.7);
  EXPECT_NEAR(std::abs(lti::freq_response(f.state_space(), 3.5)), 1.0, 1e-12);
}

TEST(LeadLag, CraneHasSmallerPhaseErrorThanFranklinPowellBelowCrossover) {
  // Figures 3.26-3.27: 200 ms at 3.5 rad/s.
  const rc::LeadLag c = crane(3.5, 0.2), f = fp(3.5, 0.2);
  for (double w = 0.3; w < 3.5; w += 0.1) {
    const double ec = std::abs(c.phase_rad(w) - 0.2 * w), ef = std::abs(f.phase_rad(w) - 0.2 * w);
    EXPECT_LT(ec, ef) << "w = " << w;
  }
  EXPECT_NEAR(c.phase_rad(3.5) - 0.7, 0.0, 1e-12);
}

TEST(LeadLag, DiscreteStepMatchesTheContinuousStepResponse) {
  const rc::LeadLag c = crane(3.5, 0.2);
  rc::DiscreteLeadLag d(c, 0.01);
  // Unit step: y(t) = K_d (1 + (T_n/T_d - 1) e^{-t/T_d}), exact at samples under ZOH.
  for (int k = 0; k < 50; ++k) {
    const double y = d.step(1.0);
    const double t = k * 0.01;
    EXPECT_NEAR(y, c.K_d() * (1 + (c.T_n_s() / c.T_d_s() - 1) * std::exp(-t / c.T_d_s())), 1e-12) << k;
  }
}

TEST(LeadLag, BadOptionsNameTheField) {
  rc::LeadLagOptions o;
  o.omega_c_rad_s = -1;
  try {
    rc::LeadLag l(o);
    FAIL();
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "wc");
    EXPECT_EQ(e.value(), "-1");
  }
  o.omega_c_rad_s = 3.5;
  o.delay_s = -0.1;
  EXPECT_THROW(rc::LeadLag{o}, reckon::InputError);
}

TEST(Washout, ThesisConstantAt30Hz) {
  const rc::Washout w(1.0);
  EXPECT_DOUBLE_EQ(rc::thesis_frame_s(30), 0.033);
  EXPECT_NEAR(w.discrete_pole(rc::thesis_frame_s(30)), 0.96754, 5e-6);  // thesis 4.2.2
  EXPECT_NEAR(w.discrete_pole(1.0 / 30), std::exp(-1.0 / 30), 1e-15);   // exact period: 0.96722
  EXPECT_NEAR(w.discrete_pole(1.0 / 30), 0.96722, 5e-6);
  EXPECT_DOUBLE_EQ(rc::thesis_frame_s(130), 0.007);
}

TEST(Washout, ZeroDcGainUnitHighFrequencyGain) {
  const rc::Washout w(1.0);
  EXPECT_LT(std::abs(lti::freq_response(w.state_space(), 1e-6)), 1e-5);
  EXPECT_NEAR(std::abs(lti::freq_response(w.state_space(), 1e6)), 1.0, 1e-6);
  EXPECT_NEAR(std::abs(lti::freq_response(w.state_space(), 1.0)), 1 / std::sqrt(2.0), 1e-12);  // corner at a = 1/tau
  // Complement: unit DC gain, zero at high frequency.
  EXPECT_NEAR(std::abs(lti::freq_response(w.complement_state_space(), 1e-6)), 1.0, 1e-9);
  EXPECT_LT(std::abs(lti::freq_response(w.complement_state_space(), 1e6)), 1e-5);
  // Discrete: a constant input washes out as A^k, the continuous step response at the samples.
  rc::DiscreteWashout d(w, 0.033);
  for (int k = 0; k < 300; ++k) EXPECT_NEAR(d.step(2.0), 2.0 * std::pow(0.967538559589032, k), 1e-12);
  EXPECT_LT(std::abs(d.step(2.0)), 2e-4);
  // Alternating input (Nyquist): gain 2 K_B/(1 + A) of the ZOH form.
  rc::DiscreteWashout n(w, 0.033);
  double last = 0;
  for (int k = 0; k < 2000; ++k) last = n.step(k % 2 ? 1.0 : -1.0);
  EXPECT_NEAR(std::abs(last), 2.0 / (1 + 0.967538559589032), 1e-9);
}

TEST(DisplayLaw, Eq414And415WithAndWithoutWashout) {
  rc::DisplayLaw plain(0.05);
  EXPECT_DOUBLE_EQ(plain.step(0.2, 0.15), 0.05 + 0.2 - 0.15);
  rc::DisplayLaw washed(0.05, rc::Washout(1.0), 0.033);
  EXPECT_DOUBLE_EQ(washed.step(0.2, 0.15), 0.05 + 0.05);  // first frame passes the difference
  double v = 0;
  for (int k = 0; k < 600; ++k) v = washed.step(0.2, 0.15);
  EXPECT_NEAR(v, 0.05, 1e-6);  // back to the boresight
  rc::Trim trim{(lti::Vector(2) << 0.1, 0.0).finished(), 0.2, 0.0};
  lti::Vector out(2);
  double du = 0;
  rc::subtract_trim(trim, (lti::Vector(2) << 0.15, 0.01).finished(), 0.25, out, du);
  EXPECT_NEAR(out(0), 0.05, 1e-15);
  EXPECT_NEAR(out(1), 0.01, 1e-15);
  EXPECT_NEAR(du, 0.05, 1e-15);
  lti::Vector wrong(3);
  EXPECT_THROW(rc::subtract_trim(trim, wrong, 0.0, out, du), reckon::InputError);
}
