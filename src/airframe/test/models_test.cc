// Short-period state space (eq. 4.4-4.9), the 3-state pitch model, the
// theta/delta_e and q/delta_e transfer functions (A.2, A.3), and the
// control-system blocks.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe/blocks.h"
#include "airframe/literal_factors.h"
#include "airframe/short_period.h"
#include "common/error.h"
#include "response.h"

namespace reckon::airframe {
namespace {

using cd = std::complex<double>;
using test::eval_ss;
using test::eval_tf;

// F-8 landing derivatives in ft/s units (u0 = 337.05 ft/s); only ratios matter.
DimensionalDerivatives f8_landing() {
  DimensionalDerivatives d;
  d.u0_m_s = 337.05;
  d.Z_alpha_m_s2 = -291.8548348145286;
  d.Z_delta_e_m_s2 = -44.9614204984544;
  d.M_alpha_per_s2 = -3.3039561664190193;
  d.M_alpha_dot_per_s = -0.04858153615419867;
  d.M_q_per_s = -0.6940219450599812;
  d.M_delta_e_per_s2 = -5.2863298662704326;
  return d;
}

TEST(ShortPeriodModel, MatricesOfEquations46And47) {
  const auto d = f8_landing();
  const auto sp = short_period_model(d);
  const double za = d.Z_alpha_m_s2 / d.u0_m_s, zd = d.Z_delta_e_m_s2 / d.u0_m_s;
  EXPECT_DOUBLE_EQ(sp.A()(0, 0), za);
  EXPECT_DOUBLE_EQ(sp.A()(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(sp.A()(1, 0), d.M_alpha_per_s2 + d.M_alpha_dot_per_s * za);
  EXPECT_DOUBLE_EQ(sp.A()(1, 1), d.M_q_per_s + d.M_alpha_dot_per_s);
  EXPECT_DOUBLE_EQ(sp.B()(0, 0), zd);
  EXPECT_DOUBLE_EQ(sp.B()(1, 0), d.M_delta_e_per_s2 + d.M_alpha_dot_per_s * zd);
  EXPECT_EQ(sp.C(), (lti::Matrix(1, 2) << 0.0, 1.0).finished());
  EXPECT_EQ(sp.D()(0, 0), 0.0);
  ASSERT_EQ(sp.states.size(), 2u);
  EXPECT_EQ(sp.states[0].name, "alpha");
  EXPECT_EQ(sp.states[0].unit, "rad");
  EXPECT_EQ(sp.states[1].unit, "rad/s");
  EXPECT_EQ(sp.inputs[0].name, "delta_e");
}

TEST(ShortPeriodModel, EigenvaluesAreTheShortPeriodRoots) {
  const auto d = f8_landing();
  const auto lf = literal_factors(d);
  const Eigen::VectorXcd ev = short_period_model(d).A().eigenvalues();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(std::abs(ev(i)), lf.omega_sp_rad_s, 1e-12);
    EXPECT_NEAR(-ev(i).real() / std::abs(ev(i)), lf.zeta_sp, 1e-12);
  }
}

TEST(PitchAttitudeModel, FrequencyResponseEqualsA2A3TransferFunctions) {
  const auto d = f8_landing();
  const auto sys = pitch_attitude_model(d);
  ASSERT_EQ(sys.n_states(), 3);
  EXPECT_EQ(sys.states[2].name, "theta");
  EXPECT_EQ(sys.outputs[0].name, "theta");
  const auto th = theta_per_elevator(d), q = q_per_elevator(d);
  const auto lf = literal_factors(d);
  for (double w : {0.05, 0.5, 1.976, 7.0, 40.0}) {
    const cd s(0.0, w);
    EXPECT_LT(std::abs(eval_ss(sys, s, 0) - eval_tf(th, s)), 1e-12 * std::abs(eval_tf(th, s)));
    EXPECT_LT(std::abs(eval_ss(sys, s, 1) - eval_tf(q, s)), 1e-12 * std::abs(eval_tf(q, s)));
    // Literal-factor form: -K_theta (s + 1/T) / (s (s^2 + 2 zeta w s + w^2)).
    const double W = lf.omega_sp_rad_s;
    const cd lit = -lf.K_theta * (s + 1.0 / lf.T_theta2_s) / (s * (s * s + 2.0 * lf.zeta_sp * W * s + W * W));
    EXPECT_LT(std::abs(lit - eval_tf(th, s)), 1e-12 * std::abs(lit));
  }
  // Body-axis sign: positive (trailing-edge-down) elevator pitches nose down.
  EXPECT_LT(th.num(0), 0.0);
}

TEST(Blocks, RealisationsHaveUnitDcGainAndPhysicalStates) {
  const Block act{"secondary_actuator", (lti::Vector(1) << 15876.0).finished(),
                  (lti::Vector(3) << 1.0, 176.0, 15876.0).finished()};
  const auto sys = realise(act, {"delta_e", "rad"});
  ASSERT_EQ(sys.n_states(), 2);
  EXPECT_EQ(sys.states[0].name, "secondary_actuator");
  EXPECT_EQ(sys.states[0].unit, "rad");
  EXPECT_EQ(sys.states[1].unit, "rad/s");
  EXPECT_NEAR(std::abs(eval_ss(sys, cd(0.0, 1e-9))), 1.0, 1e-9);
  // omega_n = 126 rad/s: |G(j126)| = 1/(2 zeta) with 2 zeta = 176/126.
  EXPECT_NEAR(std::abs(eval_ss(sys, cd(0.0, 126.0))), 126.0 / 176.0, 1e-12);
  const auto lag = realise(first_order_lag("power_actuator", 12.5), {"delta_e", "rad"});
  EXPECT_NEAR(std::arg(eval_ss(lag, cd(0.0, 12.5))), -M_PI / 4, 1e-12);
}

TEST(Blocks, NonConstantNumeratorUsesCanonicalForm) {
  const Block lead{"lead", (lti::Vector(2) << 2.0, 1.0).finished(), (lti::Vector(2) << 0.5, 1.0).finished()};
  const auto sys = realise(lead, {"u", "rad"});
  for (double w : {0.1, 1.0, 10.0}) {
    const cd s(0.0, w);
    EXPECT_LT(std::abs(eval_ss(sys, s) - (2.0 * s + 1.0) / (0.5 * s + 1.0)), 1e-12);
  }
}

TEST(Blocks, RejectsBadBlocks) {
  EXPECT_THROW(validate(Block{"b", (lti::Vector(3) << 1, 2, 3).finished(), (lti::Vector(2) << 1, 1).finished()}, "b"),
               InputError);  // improper
  EXPECT_THROW(validate(Block{"b", (lti::Vector(1) << 1).finished(), (lti::Vector(2) << 1, -1).finished()}, "b"),
               InputError);  // unstable
  EXPECT_THROW(validate(Block{"b", (lti::Vector(1) << NAN).finished(), (lti::Vector(2) << 1, 1).finished()}, "b"),
               InputError);
  EXPECT_THROW(validate(Block{"b", (lti::Vector(1) << 1).finished(), (lti::Vector(2) << 0, 1).finished()}, "b"),
               InputError);  // zero leading coefficient
  try {
    validate(Block{"b", (lti::Vector(1) << 1).finished(), (lti::Vector(2) << 1, -1).finished()}, "actuators[0]");
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "actuators[0].den");
  }
}

TEST(Blocks, PitchRateFeedbackWashout) {
  const auto h = pitch_rate_feedback_block({0.25, 1.0});
  // H = [0, 0.25 s/(s+1)]: theta does not feed back, q is washed out.
  for (double w : {0.1, 1.0, 10.0}) {
    const cd s(0.0, w);
    EXPECT_LT(std::abs(eval_ss(h, s, 0, 0)), 1e-15);
    EXPECT_LT(std::abs(eval_ss(h, s, 0, 1) - 0.25 * s / (s + 1.0)), 1e-12);
  }
  EXPECT_NEAR(std::abs(eval_ss(h, cd(0.0, 1e-8), 0, 1)), 0.0, 1e-8);
  const auto plain = pitch_rate_feedback_block({0.25, 0.0});
  EXPECT_EQ(plain.n_states(), 0);
  EXPECT_EQ(plain.D()(0, 1), 0.25);
}

TEST(Blocks, PermuteStatesIsASimilarityTransform) {
  const auto sys = pitch_attitude_model(f8_landing());
  const auto p = permute_states(sys, {2, 0, 1});
  EXPECT_EQ(p.states[0].name, "theta");
  EXPECT_EQ(p.states[1].name, "alpha");
  for (double w : {0.3, 3.0}) EXPECT_LT(std::abs(eval_ss(p, cd(0, w)) - eval_ss(sys, cd(0, w))), 1e-12);
  // A wrong order is a bug in the caller (every order is built in code).
  EXPECT_DEATH(permute_states(sys, {0, 0, 1}), "breaks the permutation");
  EXPECT_DEATH(permute_states(sys, {0, 1}), "every state once");
}

}  // namespace
}  // namespace reckon::airframe
