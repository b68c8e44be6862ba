// The built-in catalogue (data/aircraft): every aircraft loads, literal
// factors reproduce Tables A.1/A.2, and the pilot models have the pilot's
// sign, the baseline delay and the control system of their mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "airframe/catalogue.h"
#include "airframe/short_period.h"
#include "airframe/units.h"
#include "lti/frequency_response.h"
#include "common/error.h"
#include "response.h"
#include "thesis_csv.h"

namespace reckon::airframe {
namespace {

using cd = std::complex<double>;
using test::eval_ss;
using test::eval_tf;

void expect_printed(double computed, const std::string& printed, const std::string& what) {
  const double unit = std::pow(10.0, -test::printed_decimals(printed));
  EXPECT_LE(std::abs(computed - std::stod(printed)), 0.5 * unit + 1e-12)
      << what << ": computed " << computed << ", printed " << printed;
}

TEST(Catalogue, ListsTheSevenBuiltInAircraft) {
  const std::vector<std::string> expected{"f8-dfbw-formation", "f8-dfbw-landing", "utility-uav", "vra-105",
                                          "vra-105-15k",       "vra-75",          "vra-86"};
  EXPECT_EQ(catalogue_names(), expected);
  for (const auto& n : expected) {
    const Aircraft a = load_catalogue_aircraft(n);
    EXPECT_EQ(a.name, n);
    EXPECT_FALSE(a.description.empty());
    const auto m = a.pilot_model();
    EXPECT_EQ(m.states[0].name, "alpha");
    EXPECT_EQ(m.states[1].name, "q");
    EXPECT_EQ(m.states[2].name, "theta");
    EXPECT_EQ(m.outputs[0].name, "theta");
    EXPECT_EQ(m.inputs[0].name, "stick");
    EXPECT_EQ(m.delay_s(), a.delay_s);
    EXPECT_FALSE(std::signbit(m.D()(0, 0))) << n << ": D = -0";
    // Pilot's sign: aft stick gives a positive steady pitch rate, i.e.
    // lim_{s->0} s theta/x_s > 0 (theta/x_s has one integrator).
    const cd s(0.0, 1e-6);
    EXPECT_GT((s * eval_ss(m, s)).real(), 0.0) << n;
    EXPECT_NEAR((s * eval_ss(m, s)).imag(), 0.0, 1e-3 * std::abs(s * eval_ss(m, s))) << n;
  }
}

TEST(Catalogue, UnknownNameListsTheKnownOnes) {
  try {
    load_catalogue_aircraft("concorde");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "aircraft");
    EXPECT_EQ(e.value(), "concorde");
    const std::string msg = e.what();
    EXPECT_NE(msg.find("concorde"), std::string::npos);
    EXPECT_NE(msg.find("utility-uav"), std::string::npos);
    EXPECT_NE(msg.find("vra-105-15k"), std::string::npos);
  }
  EXPECT_THROW(load_catalogue_aircraft("f8-dfbw-landing:cas"), InputError);
}

TEST(Catalogue, UtilityUavAppendixG) {
  const Aircraft a = load_catalogue_aircraft("utility-uav");
  EXPECT_DOUBLE_EQ(a.delay_s, 0.183);
  EXPECT_NEAR(a.elevator_deadband_rad, 0.25 * units::rad_per_deg, 1e-15);
  EXPECT_NEAR(a.elevator_limit_rad, 20.0 * units::rad_per_deg, 1e-15);
  EXPECT_NEAR(a.stick_gain, 20.0 * units::rad_per_deg, 1e-15);
  EXPECT_NEAR(a.flight_condition.airspeed_m_s, 69.7 * units::m_per_ft, 1e-12);
  // Eq. A.4-A.9 in ft/slug units with the per-degree derivatives converted.
  const double Q = 5.775, S = 16.67, c = 1.67, Iy = 5.25, m = 1.426, u0 = 69.7, r = 180.0 / M_PI;
  const auto& d = a.derivatives;
  EXPECT_NEAR(d.M_q_per_s, -24.0 * c / (2 * u0) * Q * S * c / Iy, 1e-12);
  EXPECT_NEAR(d.M_alpha_per_s2, 0.0005 * r * Q * S * c / Iy, 1e-12);
  EXPECT_NEAR(d.M_delta_e_per_s2, -0.018 * r * Q * S * c / Iy, 1e-12);
  EXPECT_NEAR(d.Z_alpha_m_s2 / d.u0_m_s, -0.088 * r * Q * S / m / u0, 1e-12);
  EXPECT_NEAR(d.Z_delta_e_m_s2 / d.u0_m_s, -0.0031 * r * Q * S / m / u0, 1e-12);
  EXPECT_EQ(d.M_alpha_dot_per_s, 0.0);
  // The very high damping the thesis remarks on: an overdamped short period.
  const auto lf = a.literal_factors();
  const double Mq = -24.0 * c / (2 * u0) * Q * S * c / Iy, Ma = 0.0005 * r * Q * S * c / Iy;
  const double Za_u0 = -0.088 * r * Q * S / m / u0;
  EXPECT_NEAR(lf.omega_sp_rad_s, std::sqrt(Za_u0 * Mq - Ma), 1e-12);  // A.13: 6.490 rad/s
  EXPECT_NEAR(lf.zeta_sp, -(Mq + Za_u0) / (2 * lf.omega_sp_rad_s), 1e-12);  // A.14: 1.054
  EXPECT_GT(lf.zeta_sp, 1.0);
  EXPECT_GT(lf.K_theta, 0.0);
  // The pilot model is -K_G theta/delta_e with the 0.183 s delay, nothing else.
  const auto pm = a.pilot_model();
  EXPECT_EQ(pm.n_states(), 3);
  EXPECT_DOUBLE_EQ(pm.delay_s(), 0.183);
  const auto th = theta_per_elevator(d);
  for (double w : {0.1, 1.0, 10.0})
    EXPECT_LT(std::abs(eval_ss(pm, cd(0, w)) + a.stick_gain * eval_tf(th, cd(0, w))), 1e-12 * std::abs(eval_tf(th, cd(0, w))));
  EXPECT_TRUE(a.modes.empty());
}

TEST(Catalogue, F8LiteralFactorsReproduceTableA1) {
  const auto rows = test::read_thesis_csv("a1_f8_short_period.csv");
  const char* names[] = {"f8-dfbw-landing", "f8-dfbw-formation"};
  for (int i = 0; i < 2; ++i) {
    const auto lf = load_catalogue_aircraft(names[i]).literal_factors();
    std::printf("Table A.1 %-18s omega %.4f (%s) zeta %.4f (%s) T_theta2 %.4f (%s) K_theta %.4f (%s)\n", names[i],
                lf.omega_sp_rad_s, rows[i].at("omega_sp_rad_s").c_str(), lf.zeta_sp, rows[i].at("zeta_sp").c_str(),
                lf.T_theta2_s, rows[i].at("t_theta2_s").c_str(), lf.K_theta, rows[i].at("k_theta").c_str());
    expect_printed(lf.omega_sp_rad_s, rows[i].at("omega_sp_rad_s"), std::string(names[i]) + " omega_sp");
    expect_printed(lf.zeta_sp, rows[i].at("zeta_sp"), std::string(names[i]) + " zeta_sp");
    expect_printed(lf.T_theta2_s, rows[i].at("t_theta2_s"), std::string(names[i]) + " T_theta2");
    expect_printed(lf.K_theta, rows[i].at("k_theta"), std::string(names[i]) + " K_theta");
  }
}

TEST(Catalogue, VraLiteralFactorsAreTableA2) {
  const auto rows = test::read_thesis_csv("a2_vra_loes.csv");
  const char* names[] = {"vra-75", "vra-86", "vra-105", "vra-105-15k"};
  for (int i = 0; i < 4; ++i) {
    const Aircraft a = load_catalogue_aircraft(names[i]);
    EXPECT_EQ(a.source, AirframeSource::literal_factors);
    // Through the equivalent derivatives and back: exact, not just printed digits.
    const auto lf = a.literal_factors();
    EXPECT_NEAR(lf.omega_sp_rad_s, std::stod(rows[i].at("omega_sp_rad_s")), 1e-12) << names[i];
    EXPECT_NEAR(lf.zeta_sp, std::stod(rows[i].at("zeta_sp")), 1e-12) << names[i];
    EXPECT_NEAR(lf.T_theta2_s, std::stod(rows[i].at("t_theta2_s")), 1e-12) << names[i];
    EXPECT_NEAR(lf.K_theta, std::stod(rows[i].at("k_theta")), 1e-12) << names[i];
  }
}

// theta/delta_e_cmd of the F-8 with its actuators, by hand.
cd f8_actuators(cd s) { return 15876.0 / (s * s + 176.0 * s + 15876.0) * 12.5 / (s + 12.5); }

TEST(Catalogue, F8PitchDirectIsThePrefilterActuatorAirframeProduct) {
  const Aircraft a = load_catalogue_aircraft("f8-dfbw-landing:direct");
  EXPECT_EQ(a.mode, "direct");
  EXPECT_NEAR(a.stick_gain, 0.65 * units::rad_per_deg, 1e-15);
  const auto pm = a.pilot_model();
  EXPECT_EQ(pm.n_states(), 3 + 1 + 2 + 1);
  const auto th = theta_per_elevator(a.derivatives);
  for (double w : {0.2, 2.0, 20.0}) {
    const cd s(0, w);
    const cd expected = -a.stick_gain * 12.0 / (s + 12.0) * f8_actuators(s) * eval_tf(th, s);
    EXPECT_LT(std::abs(eval_ss(pm, s) - expected), 1e-10 * std::abs(expected)) << w;
  }
}

TEST(Catalogue, F8SasClosesTheWashedOutPitchRateLoop) {
  for (const char* mode : {"sas", "isas"}) {
    const Aircraft a = load_catalogue_aircraft(std::string("f8-dfbw-formation:") + mode);
    const double prefilter = std::string(mode) == "sas" ? 12.0 : 50.0;
    const auto& fb = *a.active_mode()->pitch_rate_feedback;
    const auto pm = a.pilot_model();
    EXPECT_EQ(pm.n_states(), 3 + 1 + 2 + 1 + 1);
    const auto th = theta_per_elevator(a.derivatives), q = q_per_elevator(a.derivatives);
    for (double w : {0.2, 2.0, 20.0}) {
      const cd s(0, w);
      const cd W = s / (s + fb.washout_rad_s);
      const cd loop = f8_actuators(s) / (1.0 - fb.gain_s * W * f8_actuators(s) * eval_tf(q, s));
      const cd expected = -a.stick_gain * prefilter / (s + prefilter) * loop * eval_tf(th, s);
      EXPECT_LT(std::abs(eval_ss(pm, s) - expected), 1e-10 * std::abs(expected)) << mode << " " << w;
    }
    // The SAS adds damping: the closed-loop short-period pair is better damped.
    double best_zeta = 0.0;
    const Eigen::VectorXcd ev = a.pitch_model().A().eigenvalues();
    for (Eigen::Index i = 0; i < ev.size(); ++i)
      if (ev(i).imag() > 0.5 && ev(i).imag() < 10.0) best_zeta = -ev(i).real() / std::abs(ev(i));
    EXPECT_GT(best_zeta, a.literal_factors().zeta_sp + 0.1) << mode;
    // Octave (control 3.x, feedback(G*act, [0 Kq*s/(s+1)], +1)): zeta = 0.844 at Kq = 0.2.
    EXPECT_NEAR(best_zeta, 0.844, 0.0006) << mode;
  }
}

TEST(Catalogue, F8LandingSasDamping) {
  // Octave: the landing short-period pair with Kq = 0.2 has zeta 0.729 at 1.975 rad/s.
  const Eigen::VectorXcd ev = load_catalogue_aircraft("f8-dfbw-landing").pitch_model().A().eigenvalues();
  int found = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i)
    if (ev(i).imag() > 0.5 && ev(i).imag() < 10.0) {
      ++found;
      EXPECT_NEAR(-ev(i).real() / std::abs(ev(i)), 0.729, 0.0006);
      EXPECT_NEAR(std::abs(ev(i)), 1.975, 0.0006);
    }
  EXPECT_EQ(found, 1);
}

TEST(Catalogue, BaselineDelayIsInTheLtiFrequencyResponse) {
  // lti::freq_response includes the model's own delay: the UAV's 0.183 s.
  const Aircraft a = load_catalogue_aircraft("utility-uav");
  const auto pm = a.pilot_model();
  const auto th = theta_per_elevator(a.derivatives);
  for (double w : {0.5, 3.0, 12.0}) {
    const cd expected = -a.stick_gain * eval_tf(th, cd(0, w)) * std::exp(cd(0, -w * 0.183));
    EXPECT_LT(std::abs(lti::freq_response(pm, w) - expected), 1e-10 * std::abs(expected)) << w;
  }
}

TEST(Catalogue, DefaultModeIsSas) {
  const Aircraft a = load_catalogue_aircraft("f8-dfbw-landing");
  EXPECT_EQ(a.mode, "sas");
  EXPECT_EQ(a.mode_names(), (std::vector<std::string>{"direct", "sas", "isas"}));
  EXPECT_THROW(a.with_mode("icas"), InputError);
}

}  // namespace
}  // namespace reckon::airframe
