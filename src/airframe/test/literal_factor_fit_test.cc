// The Nelder-Mead fit of Appendix A.2 (eq. A.15) from the Navion start of
// navion.m against Table A.2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "airframe/fmins.h"
#include "airframe/literal_factor_fit.h"
#include "airframe/units.h"
#include "common/error.h"
#include "thesis_csv.h"

namespace reckon::airframe {
namespace {

void expect_printed(double computed, const std::string& printed, const std::string& what) {
  const double unit = std::pow(10.0, -test::printed_decimals(printed));
  EXPECT_LE(std::abs(computed - std::stod(printed)), 0.5 * unit + 1e-12)
      << what << ": computed " << computed << ", printed " << printed;
}

struct Case {
  double kias;
  double altitude_ft;
};

// navion.m: U = KIAS * 6080/3600 ft/s; at 15000 ft U = U/sqrt(0.63) and
// rho = 0.0014962 slug/ft^3, else rho = 0.0023769.
double u0_m_s(const Case& c, const std::map<std::string, double>& navion) {
  return navion_true_airspeed_m_s(c.kias, c.altitude_ft > 0 ? navion.at("tas_factor_15000ft") : 1.0);
}

double rho_kg_m3(const Case& c, const std::map<std::string, double>& navion) {
  return (c.altitude_ft > 0 ? navion.at("rho_15000ft") : navion.at("rho_sea_level")) * units::kg_m3_per_slug_ft3;
}

TEST(LiteralFactorFit, NavionStartMatchesNavionListing) {
  const auto navion = test::read_parameters("a2_navion_parameters.csv");
  // navion.m at 75 KIAS, sea level, in ft/slug units.
  const double U = 75 * 6080.0 / 3600.0, Q = 0.5 * 0.0023769 * U * U, S = 184, c = 5.7, m = 2750 / 32.2, Iy = 3000;
  const auto d = navion_start(U * units::m_per_ft, navion.at("rho_sea_level") * units::kg_m3_per_slug_ft3);
  EXPECT_NEAR(d.M_q_per_s, navion.at("Cm_q") * c / (2 * U) * Q * S * c / Iy, 1e-9);
  EXPECT_NEAR(d.M_alpha_dot_per_s, navion.at("Cm_alpha_dot") * c / (2 * U) * Q * S * c / Iy, 1e-9);
  EXPECT_NEAR(d.Z_alpha_m_s2 / units::m_per_ft, -navion.at("CL_alpha_plus_CD0") * Q * S / m, 1e-7);
  EXPECT_NEAR(d.M_alpha_per_s2, navion.at("Cm_alpha") * Q * S * c / Iy, 1e-9);
  EXPECT_NEAR(d.Z_delta_e_m_s2 / units::m_per_ft, navion.at("Cz_de") * Q * S / m, 1e-7);
}

TEST(LiteralFactorFit, CostIsEquationA15) {
  const LiteralFactors target{2.6, 0.77, 0.7805, 0.0};
  const LiteralFactors lf{2.5, 0.70, 0.9, 6.0};
  const auto d = equivalent_derivatives(lf, 38.6);
  EXPECT_NEAR(fit_cost(d, target), 0.01 + 18 * 0.0049 + 36 * 0.1195 * 0.1195, 1e-12);
  EXPECT_NEAR(fit_cost(equivalent_derivatives(target.K_theta == 0 ? LiteralFactors{2.6, 0.77, 0.7805, 1.0} : target, 38.6), target),
              0.0, 1e-24);
}

TEST(LiteralFactorFit, NavionTrueAirspeedIsTheListingsConversion) {
  // 105 KIAS at 15000 ft: 105 x 6080/3600 / sqrt(0.63) = 223.42 ft/s.
  EXPECT_NEAR(navion_true_airspeed_m_s(105, 0.63) / units::m_per_ft, 105 * 6080.0 / 3600.0 / std::sqrt(0.63), 1e-9);
  EXPECT_NEAR(navion_true_airspeed_m_s(75) / units::m_per_ft, 126.6667, 1e-4);
  EXPECT_THROW(navion_true_airspeed_m_s(-1), InputError);
  EXPECT_THROW(navion_true_airspeed_m_s(75, 0.0), InputError);
}

TEST(LiteralFactorFit, TThetaFromNzAlphaIsEquationA12) {
  // 75 KIAS: (126.67 ft/s / 32.2) / 5.04 = 0.7805 (Table A.2).
  EXPECT_NEAR(T_theta2_from_nz_alpha(75 * 6080.0 / 3600.0 * units::m_per_ft, 5.04), 0.78052, 5e-5);
  EXPECT_THROW(T_theta2_from_nz_alpha(10.0, 0.0), InputError);
}

// Reproduction of Table A.2. omega_sp and zeta_sp are fitted exactly (they
// are the targets); T_theta2 is the eq. A.12 target reached by the fit;
// K_theta = -(M_delta_e + M_alpha_dot Z_delta_e/u0) depends on where the
// under-determined fit (5 unknowns, 3 targets) stops, so it reproduces only
// as closely as NLopt's Nelder-Mead path follows MATLAB fmins' (see
// docs/airframe.md for the digits).
TEST(LiteralFactorFit, ReproducesTableA2) {
  const auto navion = test::read_parameters("a2_navion_parameters.csv");
  const auto published = test::read_thesis_csv("a2_vra_literal_factors.csv");
  const auto loes = test::read_thesis_csv("a2_vra_loes.csv");
  ASSERT_EQ(loes.size(), 4u);
  for (const auto& row : loes) {
    const Case c{std::stod(row.at("airspeed_kias")), std::stod(row.at("altitude_ft"))};
    const test::CsvRow* pub = nullptr;
    for (const auto& p : published)
      if (std::stod(p.at("airspeed_kias")) == c.kias) pub = &p;
    ASSERT_NE(pub, nullptr);
    const PublishedShortPeriod in{std::stod(pub->at("m_de_per_s2")), std::stod(pub->at("omega_sp_rad_s")),
                                  std::stod(pub->at("zeta_sp")), std::stod(pub->at("nz_alpha_g_rad"))};
    const double u0 = u0_m_s(c, navion);
    const FitResult r = fit_literal_factors(in, u0, navion_start(u0, rho_kg_m3(c, navion)));
    const auto& lf = r.literal_factors;
    std::printf("Table A.2 %3.0f KIAS %5.0f ft: omega %.4f (%s) zeta %.4f (%s) T_theta2 %.5f (%s) K_theta %.4f (%s) "
                "J = %.2e, %d evaluations\n",
                c.kias, c.altitude_ft, lf.omega_sp_rad_s, row.at("omega_sp_rad_s").c_str(), lf.zeta_sp,
                row.at("zeta_sp").c_str(), lf.T_theta2_s, row.at("t_theta2_s").c_str(), lf.K_theta,
                row.at("k_theta").c_str(), r.cost, r.evaluations);
    EXPECT_LT(r.cost, 1e-12);
    EXPECT_EQ(r.derivatives.M_delta_e_per_s2, in.M_delta_e_per_s2);
    // omega_sp and zeta_sp: to the printed digits.
    expect_printed(lf.omega_sp_rad_s, row.at("omega_sp_rad_s"), "omega_sp");
    expect_printed(lf.zeta_sp, row.at("zeta_sp"), "zeta_sp");
    // T_theta2: the fit reaches the eq. A.12 target.
    EXPECT_NEAR(lf.T_theta2_s, r.target.T_theta2_s, 1e-6);
    if (c.kias == 86) {
      // Known difference: A.12 gives 0.61038 -> 0.6104; the thesis prints
      // 0.6103, where its fmins run stopped (tolerance 1e-4) short of the target.
      EXPECT_NEAR(lf.T_theta2_s, 0.61038, 1e-5);
      EXPECT_NEAR(lf.T_theta2_s, std::stod(row.at("t_theta2_s")), 1.0e-4);
    } else {
      expect_printed(lf.T_theta2_s, row.at("t_theta2_s"), "T_theta2");
    }
    // Known difference: K_theta depends on the optimiser's path through the
    // under-determined problem; NLopt ends within 0.6 % of the printed value
    // (6.354/6.322, 8.312/8.300, 12.347/12.34, 12.444/12.40).
    EXPECT_NEAR(lf.K_theta, std::stod(row.at("k_theta")), 0.006 * std::stod(row.at("k_theta")));
  }
}

// With the thesis's own optimiser (MATLAB fmins rules and default
// tolerances, run in ft/s units) the fit stops where the thesis's did: all
// four K_theta of Table A.2 to the printed digits.
TEST(LiteralFactorFit, MatlabFminsReproducesTableA2KTheta) {
  const auto navion = test::read_parameters("a2_navion_parameters.csv");
  const auto published = test::read_thesis_csv("a2_vra_literal_factors.csv");
  const auto loes = test::read_thesis_csv("a2_vra_loes.csv");
  FitOptions fmins_options;
  fmins_options.method = FitMethod::matlab_fmins;
  for (const auto& row : loes) {
    const Case c{std::stod(row.at("airspeed_kias")), std::stod(row.at("altitude_ft"))};
    const test::CsvRow* pub = nullptr;
    for (const auto& p : published)
      if (std::stod(p.at("airspeed_kias")) == c.kias) pub = &p;
    ASSERT_NE(pub, nullptr);
    const PublishedShortPeriod in{std::stod(pub->at("m_de_per_s2")), std::stod(pub->at("omega_sp_rad_s")),
                                  std::stod(pub->at("zeta_sp")), std::stod(pub->at("nz_alpha_g_rad"))};
    const double u0 = u0_m_s(c, navion);
    const FitResult r = fit_literal_factors(in, u0, navion_start(u0, rho_kg_m3(c, navion)), fmins_options);
    const auto& lf = r.literal_factors;
    std::printf("Table A.2 (fmins) %3.0f KIAS %5.0f ft: omega %.4f (%s) zeta %.4f (%s) T_theta2 %.5f (%s) "
                "K_theta %.4f (%s) J = %.2e, %d evaluations\n",
                c.kias, c.altitude_ft, lf.omega_sp_rad_s, row.at("omega_sp_rad_s").c_str(), lf.zeta_sp,
                row.at("zeta_sp").c_str(), lf.T_theta2_s, row.at("t_theta2_s").c_str(), lf.K_theta,
                row.at("k_theta").c_str(), r.cost, r.evaluations);
    expect_printed(lf.omega_sp_rad_s, row.at("omega_sp_rad_s"), "omega_sp");
    expect_printed(lf.zeta_sp, row.at("zeta_sp"), "zeta_sp");
    expect_printed(lf.K_theta, row.at("k_theta"), "K_theta");
    if (c.kias == 86)  // the same known one-digit difference as above: 0.61038 vs 0.6103
      EXPECT_NEAR(lf.T_theta2_s, 0.61038, 1e-5);
    else
      expect_printed(lf.T_theta2_s, row.at("t_theta2_s"), "T_theta2");
  }
}

TEST(Fmins, MinimisesRosenbrockLikeMatlab) {
  // fmins('banana', [-1.2 1]) converges to [1 1] (MATLAB's demo).
  const auto r = fmins([](const std::vector<double>& x) {
    return 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1 - x[0]) * (1 - x[0]);
  }, {-1.2, 1.0}, 1e-8, 1e-8, 2000);
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 1.0, 1e-4);
  EXPECT_LT(r.f, 1e-8);
}

}  // namespace
}  // namespace reckon::airframe
