// Eq. A.4-A.9 and the literal factors of eq. A.2, A.3, A.13, A.14 against
// Table A.1 (F-8 DFBW), read from the verified data in data/thesis.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe/derivatives.h"
#include "airframe/literal_factors.h"
#include "airframe/units.h"
#include "common/error.h"
#include "thesis_csv.h"

namespace reckon::airframe {
namespace {

using test::printed_decimals;
using test::read_parameters;
using test::read_thesis_csv;

// |computed - printed| within half a unit of the printed last digit.
void expect_printed(double computed, const std::string& printed, const std::string& what) {
  const double unit = std::pow(10.0, -printed_decimals(printed));
  EXPECT_LE(std::abs(computed - std::stod(printed)), 0.5 * unit + 1e-12)
      << what << ": computed " << computed << ", printed " << printed;
}

struct F8 {
  NondimensionalDerivatives c;
  MassProperties mass;
  Geometry geometry;
};

F8 f8_from_csv() {
  auto p = read_parameters("a1_f8_parameters.csv");
  F8 f;
  f.c.CL_alpha = p.at("CL_alpha");
  f.c.CD0 = 0.0;  // not given (README: 0 reproduces Table A.1)
  f.c.CL_delta_e = p.at("CL_de");
  f.c.Cm_alpha = p.at("Cm_alpha");
  f.c.Cm_alpha_dot = p.at("Cm_alpha_dot");
  f.c.Cm_q = p.at("Cm_q");
  f.c.Cm_delta_e = p.at("Cm_de");
  f.mass = {p.at("mass") * units::kg_per_slug, p.at("Iy") * units::kg_m2_per_slug_ft2};
  f.geometry = {p.at("wing_area_S") * units::m_per_ft * units::m_per_ft, p.at("chord_cbar") * units::m_per_ft,
                p.at("wingspan_b") * units::m_per_ft};
  return f;
}

FlightCondition condition_ft(double u0_ft_s, double q_psf) {
  return {u0_ft_s * units::m_per_ft, q_psf * units::pa_per_psf};
}

TEST(DimensionalDerivatives, ClosedFormInThesisUnits) {
  // Hand values in ft/slug units: Q S cbar / Iy and the eq. A.4-A.9 products.
  const F8 f = f8_from_csv();
  const double Q = 130.65, S = 375, c = 11.8, Iy = 87490, m = 621.12, u0 = 337.05;
  const auto d = dimensional_derivatives(f.c, f.mass, f.geometry, condition_ft(u0, Q));
  const double qsc_iy = Q * S * c / Iy;
  EXPECT_NEAR(d.M_q_per_s, -6.0 * c / (2 * u0) * qsc_iy, 1e-12);
  EXPECT_NEAR(d.M_alpha_dot_per_s, -0.42 * Q * S * c * c / (2 * u0 * Iy), 1e-12);
  EXPECT_NEAR(d.Z_alpha_m_s2 / units::m_per_ft, -3.7 * Q * S / m, 1e-9);
  EXPECT_NEAR(d.M_alpha_per_s2, -0.5 * qsc_iy, 1e-12);
  EXPECT_NEAR(d.M_delta_e_per_s2, -0.8 * qsc_iy, 1e-12);
  EXPECT_NEAR(d.Z_delta_e_m_s2 / units::m_per_ft, -0.57 * Q * S / m, 1e-9);
  // Unit-free ratios do not depend on the unit system.
  EXPECT_NEAR(d.Z_alpha_m_s2 / d.u0_m_s, -3.7 * Q * S / m / u0, 1e-12);
}

TEST(DimensionalDerivatives, CD0EntersZAlphaOnly) {
  F8 f = f8_from_csv();
  const auto fc = condition_ft(337.05, 130.65);
  const auto d0 = dimensional_derivatives(f.c, f.mass, f.geometry, fc);
  f.c.CD0 = 0.05;
  const auto d1 = dimensional_derivatives(f.c, f.mass, f.geometry, fc);
  EXPECT_NEAR(d1.Z_alpha_m_s2 / d0.Z_alpha_m_s2, (3.7 + 0.05) / 3.7, 1e-12);
  EXPECT_EQ(d1.M_q_per_s, d0.M_q_per_s);
  EXPECT_EQ(d1.Z_delta_e_m_s2, d0.Z_delta_e_m_s2);
}

TEST(LiteralFactors, TableA1Row1LandingToPrintedDigits) {
  const F8 f = f8_from_csv();
  const auto rows = read_thesis_csv("a1_f8_short_period.csv");
  const auto& row = rows.at(0);
  ASSERT_EQ(row.at("flight_condition"), "landing approach");
  const auto d = dimensional_derivatives(f.c, f.mass, f.geometry,
                                         condition_ft(std::stod(row.at("u0_ft_s")), std::stod(row.at("dynamic_pressure_psf"))));
  const auto lf = literal_factors(d);
  expect_printed(lf.omega_sp_rad_s, row.at("omega_sp_rad_s"), "omega_sp");
  expect_printed(lf.zeta_sp, row.at("zeta_sp"), "zeta_sp");
  expect_printed(lf.T_theta2_s, row.at("t_theta2_s"), "T_theta2");
  expect_printed(lf.K_theta, row.at("k_theta"), "K_theta");
}

TEST(LiteralFactors, TableA1Row1MisprintedAirspeedDoesNotReproduce) {
  // The printed 377.05 ft/s fails, which is why the text's 337.05 is used.
  const F8 f = f8_from_csv();
  const auto lf = literal_factors(dimensional_derivatives(f.c, f.mass, f.geometry, condition_ft(377.05, 130.65)));
  EXPECT_GT(std::abs(lf.omega_sp_rad_s - 1.976), 0.02);
  EXPECT_GT(std::abs(lf.T_theta2_s - 1.276), 0.1);
}

TEST(LiteralFactors, TableA1Row2FormationWithAssumedAirspeed) {
  // Q = 277 psf is from the text; the true airspeed is not stated. 662 ft/s
  // (the middle of the 661.8-662.2 ft/s band that reproduces all four
  // printed numbers) is the catalogue's value; docs/airframe.md.
  const F8 f = f8_from_csv();
  const auto rows = read_thesis_csv("a1_f8_short_period.csv");
  const auto& row = rows.at(1);
  const auto lf = literal_factors(dimensional_derivatives(f.c, f.mass, f.geometry,
                                                          condition_ft(662.0, std::stod(row.at("dynamic_pressure_psf")))));
  expect_printed(lf.omega_sp_rad_s, row.at("omega_sp_rad_s"), "omega_sp");
  expect_printed(lf.zeta_sp, row.at("zeta_sp"), "zeta_sp");
  expect_printed(lf.T_theta2_s, row.at("t_theta2_s"), "T_theta2");
  expect_printed(lf.K_theta, row.at("k_theta"), "K_theta");
  // Known difference: the standard-atmosphere TAS for Q = 277 psf at
  // 20000 ft (rho = 0.0012673 slug/ft^3), 661.2 ft/s, gives T_theta2 = 1.182.
  const double u_std = std::sqrt(2 * 277.0 / 0.0012673);
  const auto lf_std = literal_factors(dimensional_derivatives(f.c, f.mass, f.geometry, condition_ft(u_std, 277.0)));
  EXPECT_NEAR(lf_std.T_theta2_s, 1.182, 0.0005);
}

TEST(LiteralFactors, EquivalentDerivativesRoundTrip) {
  const LiteralFactors lf{3.54, 0.71, 0.6296, 12.40};
  const auto d = equivalent_derivatives(lf, 68.1);
  const auto back = literal_factors(d);
  EXPECT_NEAR(back.omega_sp_rad_s, lf.omega_sp_rad_s, 1e-12);
  EXPECT_NEAR(back.zeta_sp, lf.zeta_sp, 1e-12);
  EXPECT_NEAR(back.T_theta2_s, lf.T_theta2_s, 1e-12);
  EXPECT_NEAR(back.K_theta, lf.K_theta, 1e-12);
  EXPECT_EQ(d.M_alpha_dot_per_s, 0.0);
  EXPECT_EQ(d.Z_delta_e_m_s2, 0.0);
  EXPECT_NEAR(d.Z_alpha_m_s2 / d.u0_m_s, -1.0 / 0.6296, 1e-12);
}

TEST(LiteralFactors, UnstableShortPeriodHasNone) {
  DimensionalDerivatives d{50.0, -100.0, 0.0, 20.0, 0.0, -0.5, -10.0};  // M_alpha > Z_alpha M_q / u0
  EXPECT_THROW(literal_factors(d), NumericalError);
}

TEST(DimensionalDerivatives, RejectsNonPhysicalInput) {
  const F8 f = f8_from_csv();
  const auto fc = condition_ft(337.05, 130.65);
  auto with = [&](auto edit) {
    F8 g = f;
    FlightCondition c = fc;
    edit(g, c);
    return [g, c] { dimensional_derivatives(g.c, g.mass, g.geometry, c); };
  };
  auto expect_field = [](auto fn, const std::string& field, const std::string& value) {
    try {
      fn();
      ADD_FAILURE() << "no InputError for " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field);
      EXPECT_EQ(e.value(), value);
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos);
    }
  };
  expect_field(with([](F8& g, FlightCondition&) { g.mass.mass_kg = 0.0; }), "mass", "0");
  expect_field(with([](F8& g, FlightCondition&) { g.mass.Iyy_kg_m2 = -1.0; }), "Iyy", "-1");
  expect_field(with([](F8&, FlightCondition& c) { c.airspeed_m_s = NAN; }), "airspeed", "NaN");
  expect_field(with([](F8&, FlightCondition& c) { c.dynamic_pressure_pa = INFINITY; }), "dynamic_pressure", "Inf");
  expect_field(with([](F8& g, FlightCondition&) { g.c.Cm_q = NAN; }), "Cm_q", "NaN");
  expect_field(with([](F8& g, FlightCondition&) { g.geometry.chord_m = 0.0; }), "chord", "0");
}

}  // namespace
}  // namespace reckon::airframe
