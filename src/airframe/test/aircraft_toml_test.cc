// Aircraft TOML reading: units in field names, and every kind of bad input
// raising InputError that names the field and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "airframe/aircraft_toml.h"
#include "airframe/units.h"
#include "common/error.h"

namespace reckon::airframe {
namespace {

const std::string kGood = R"(
name = "test"
[flight_condition]
airspeed_ft_s = 69.7
dynamic_pressure_psf = 5.775
[mass]
mass_slug = 1.426
Iyy_slug_ft2 = 5.25
[geometry]
chord_ft = 1.67
wing_area_ft2 = 16.67
[stability_derivatives]
CL_delta_e_per_deg = 0.0031
CL_alpha_per_deg = 0.088
Cm_delta_e_per_deg = -0.018
Cm_alpha_per_deg = 0.0005
Cm_q_per_rad = -24.0
[control]
delay_s = 0.183
elevator_deadband_deg = 0.25
elevator_limit_deg = 20.0
stick_gain_deg_per_unit = 20.0
)";

// kGood with the line starting `key =` replaced (or removed if repl is "").
std::string edit(const std::string& key, const std::string& repl) {
  const std::regex line("(^|\n)" + key + " = [^\n]*");
  const std::string out = std::regex_replace(kGood, line, repl.empty() ? std::string("$1") : "$1" + repl);
  EXPECT_NE(out, kGood) << key;
  return out;
}

void expect_error(const std::string& text, const std::string& field, const std::string& value) {
  try {
    parse_aircraft_toml(text, "test.toml");
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.value(), value) << e.what();
    const std::string msg = e.what();
    EXPECT_NE(msg.find(field), std::string::npos);
    EXPECT_NE(msg.find(value), std::string::npos);
  }
}

TEST(AircraftToml, ReadsUnitsInFieldNames) {
  const Aircraft a = parse_aircraft_toml(kGood, "test.toml");
  EXPECT_EQ(a.name, "test");
  EXPECT_NEAR(a.flight_condition.airspeed_m_s, 69.7 * 0.3048, 1e-12);
  EXPECT_NEAR(a.flight_condition.dynamic_pressure_pa, 5.775 * units::pa_per_psf, 1e-9);
  EXPECT_NEAR(a.stability_derivatives->CL_alpha, 0.088 * 180.0 / M_PI, 1e-12);
  EXPECT_NEAR(a.stability_derivatives->Cm_q, -24.0, 0.0);
  EXPECT_NEAR(a.elevator_deadband_rad, 0.25 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(a.delay_s, 0.183);
  // The same aircraft in SI gives the same model.
  std::string si = kGood;
  si = edit("airspeed_ft_s", "airspeed_m_s = " + std::to_string(69.7 * 0.3048));
  const Aircraft b = parse_aircraft_toml(si, "si.toml");
  EXPECT_NEAR(b.short_period().A()(0, 0), a.short_period().A()(0, 0), 1e-6);
}

TEST(AircraftToml, DensityInsteadOfDynamicPressure) {
  const std::string t = edit("dynamic_pressure_psf", "density_slug_ft3 = 0.0023769");
  const Aircraft a = parse_aircraft_toml(t, "t.toml");
  EXPECT_NEAR(a.flight_condition.dynamic_pressure_pa / units::pa_per_psf, 0.5 * 0.0023769 * 69.7 * 69.7, 1e-9);
}

TEST(AircraftToml, DimensionalDerivativesAndLiteralFactorForms) {
  const std::string dim = R"(
name = "dim"
[flight_condition]
airspeed_ft_s = 337.05
[dimensional_derivatives]
Z_alpha_ft_s2 = -291.85
Z_delta_e_ft_s2 = -44.96
M_alpha_per_s2 = -3.304
M_alpha_dot_per_s = -0.0486
M_q_per_s = -0.694
M_delta_e_per_s2 = -5.286
[control]
delay_s = 0
elevator_limit_deg = 20
stick_gain_rad_per_unit = 1
)";
  const Aircraft a = parse_aircraft_toml(dim, "dim.toml");
  EXPECT_NEAR(a.literal_factors().omega_sp_rad_s, 1.976, 0.001);
  EXPECT_NEAR(a.short_period().A()(0, 0), -291.85 / 337.05, 1e-12);

  const std::string lit = R"(
name = "lit"
[flight_condition]
airspeed_ft_s = 126.67
[literal_factors]
omega_sp_rad_s = 2.6
zeta_sp = 0.77
T_theta2_s = 0.7805
K_theta_per_s2 = 6.322
[control]
delay_s = 0.1
elevator_limit_rad = 0.3
stick_gain_rad_per_unit = 0.3
)";
  const Aircraft b = parse_aircraft_toml(lit, "lit.toml");
  EXPECT_NEAR(b.literal_factors().T_theta2_s, 0.7805, 1e-12);
  EXPECT_EQ(b.pilot_model().delay_s(), 0.1);
}

TEST(AircraftToml, BadLiteralFactors) {
  const std::string lit = R"(
name = "lit"
[flight_condition]
airspeed_ft_s = 126.67
[literal_factors]
omega_sp_rad_s = 2.6
zeta_sp = 0.77
T_theta2_s = 0.7805
K_theta_per_s2 = 6.322
[control]
delay_s = 0.1
elevator_limit_rad = 0.3
stick_gain_rad_per_unit = 0.3
)";
  parse_aircraft_toml(lit, "lit.toml");  // valid as written
  expect_error(std::regex_replace(lit, std::regex("omega_sp_rad_s = 2.6"), "omega_sp_rad_s = 0"),
               "literal_factors.omega_sp_rad_s", "0");
  expect_error(std::regex_replace(lit, std::regex("T_theta2_s = 0.7805"), "T_theta2_s = -1"), "literal_factors.T_theta2_s",
               "-1");
  expect_error(std::regex_replace(lit, std::regex("zeta_sp = 0.77"), "zeta_sp = nan"), "literal_factors.zeta_sp", "NaN");
  expect_error(std::regex_replace(lit, std::regex("K_theta_per_s2 = 6.322"), "K_theta_per_s2 = 0"),
               "literal_factors.K_theta_per_s2", "0");
}

TEST(AircraftToml, MalformedToml) {
  try {
    parse_aircraft_toml("name = \"x\"\n[flight_condition\nairspeed_ft_s = 1\n", "bad.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bad.toml");
    EXPECT_NE(e.value().find("line 2"), std::string::npos) << e.what();
  }
}

TEST(AircraftToml, MissingFields) {
  expect_error(edit("name", ""), "name", "(missing)");
  expect_error(edit("Cm_q_per_rad", ""), "stability_derivatives.Cm_q_per_rad or Cm_q_per_deg", "(missing)");
  expect_error(edit("mass_slug", ""), "mass.mass_kg or mass_slug", "(missing)");
  expect_error(edit("delay_s", ""), "control.delay_s", "(missing)");
  expect_error(edit("dynamic_pressure_psf", ""), "flight_condition.dynamic_pressure_pa or dynamic_pressure_psf",
               "(missing)");
}

TEST(AircraftToml, NanAndInf) {
  expect_error(edit("Cm_alpha_per_deg", "Cm_alpha_per_deg = nan"), "stability_derivatives.Cm_alpha_per_deg", "NaN");
  expect_error(edit("airspeed_ft_s", "airspeed_ft_s = inf"), "flight_condition.airspeed_ft_s", "Inf");
  expect_error(edit("delay_s", "delay_s = -inf"), "control.delay_s", "-Inf");
}

TEST(AircraftToml, NonPhysicalValues) {
  expect_error(edit("mass_slug", "mass_slug = 0"), "mass.mass_slug", "0");
  expect_error(edit("mass_slug", "mass_slug = -1.426"), "mass.mass_slug", "-1.426");
  expect_error(edit("Iyy_slug_ft2", "Iyy_slug_ft2 = 0"), "mass.Iyy_slug_ft2", "0");
  expect_error(edit("Iyy_slug_ft2", "Iyy_slug_ft2 = -5.25"), "mass.Iyy_slug_ft2", "-5.25");
  expect_error(edit("delay_s", "delay_s = -0.01"), "control.delay_s", "-0.01");
  expect_error(edit("chord_ft", "chord_ft = 0.0"), "geometry.chord_ft", "0");
  expect_error(edit("dynamic_pressure_psf", "dynamic_pressure_psf = -5.775"), "flight_condition.dynamic_pressure_psf",
               "-5.775");
  expect_error(edit("elevator_deadband_deg", "elevator_deadband_deg = -0.25"), "control.elevator_deadband_deg", "-0.25");
  expect_error(edit("elevator_limit_deg", "elevator_limit_deg = 0"), "control.elevator_limit_deg", "0");
  expect_error(edit("stick_gain_deg_per_unit", "stick_gain_deg_per_unit = -1"), "control.stick_gain_deg_per_unit", "-1");
}

TEST(AircraftToml, WrongTypesAndDuplicates) {
  expect_error(edit("airspeed_ft_s", "airspeed_ft_s = \"fast\""), "flight_condition.airspeed_ft_s", "\"fast\"");
  expect_error(edit("airspeed_ft_s", "airspeed_ft_s = 69.7\nairspeed_m_s = 21.2"), "flight_condition.airspeed_m_s",
               "21.2");
}

TEST(AircraftToml, ExactlyOneAirframeTable) {
  const std::string both = kGood + "[literal_factors]\nomega_sp_rad_s = 2\nzeta_sp = 0.7\nT_theta2_s = 1\nK_theta_per_s2 = 1\n";
  expect_error(both, "test.toml", "2 airframe tables");
}

TEST(AircraftToml, ModesAndBlocks) {
  const std::string t = kGood + R"(
[[actuators]]
name = "servo"
num = [20.0]
den = [1.0, 20.0]
[[modes]]
name = "sas"
pitch_rate_gain_s = 0.1
pitch_rate_washout_rad_s = 1.0
[[modes.prefilters]]
num = [10.0]
den = [1.0, 10.0]
)";
  const Aircraft a = parse_aircraft_toml(t, "t.toml");
  EXPECT_EQ(a.mode, "sas");
  EXPECT_EQ(a.pilot_model().n_states(), 3 + 1 + 1 + 1);
  expect_error(kGood + "[[actuators]]\nnum = [1.0]\nden = [1.0, -2.0]\n", "actuators[0].den", "[1, -2]");
  expect_error("default_mode = \"x\"\n" + kGood, "default_mode", "x");
  expect_error("default_mode = \"x\"\n" + t, "default_mode", "x");
}

TEST(AircraftToml, MissingFile) { EXPECT_THROW(load_aircraft_toml("/nonexistent/x.toml"), InputError); }

}  // namespace
}  // namespace reckon::airframe
