#pragma once
// The Nelder-Mead fit of dimensional derivatives to published literal
// factors (thesis Appendix A.2, navion.m/pcost.m): find M_q, M_alpha_dot,
// Z_alpha, M_alpha and Z_delta_e, with M_delta_e fixed at the published
// value, that minimise eq. A.15
//
//   J = (omega_hat - omega)^2 + 18 (zeta_hat - zeta)^2 + 36 (T_hat - T)^2
//
// where the hatted values come from eq. A.13, A.14 and the A.3 ratio, and
// T_theta2 = u0 / (g n_z_alpha) (eq. A.12). NLopt's Nelder-Mead (LN_NELDERMEAD)
// starts from the Navion values of navion.m with a simplex of 5 % steps
// (the initial simplex of MATLAB's fmins that the thesis used). Because the
// problem is under-determined, K_theta depends on the optimiser's path;
// FitMethod::matlab_fmins follows the thesis's optimiser and reproduces
// Table A.2's K_theta column (docs/airframe.md).
#include "airframe/derivatives.h"
#include "airframe/literal_factors.h"

namespace reckon::airframe {

// One row of the Princeton VRA table in A.2 (a2_vra_literal_factors.csv).
struct PublishedShortPeriod {
  double M_delta_e_per_s2 = 0.0;
  double omega_sp_rad_s = 0.0;
  double zeta_sp = 0.0;
  double nz_alpha_g_per_rad = 0.0;
};

// Eq. A.12 with the thesis's g = 32.2 ft/s^2.
double T_theta2_from_nz_alpha(double u0_m_s, double nz_alpha_g_per_rad);

// navion.m's true airspeed from the indicated one: U = KIAS x 6080/3600 ft/s
// at sea level, U / sqrt(tas_factor) above it (the listing's 0.63 at 15000 ft);
// tas_factor = 1 at sea level.
double navion_true_airspeed_m_s(double kias, double tas_factor = 1.0);

// Navion (Nelson) derivatives of navion.m at true airspeed u0 and density rho:
// S = 184 ft^2, cbar = 5.7 ft, W = 2750 lb, Iy = 3000 slug ft^2, Cm_q = -9.96,
// Cm_alpha_dot = -4.36, Cm_alpha = -0.683, Cz_delta_e = -0.355,
// CL_alpha + CD0 = 4.44 + 0.05 (per rad). M_delta_e is left at zero (the fit
// fixes it at the published value).
DimensionalDerivatives navion_start(double u0_m_s, double density_kg_m3);

struct FitWeights {  // eq. A.15
  double omega = 1.0;
  double zeta = 18.0;
  double T_theta2 = 36.0;
};

enum class FitMethod {
  nlopt_nelder_mead,  // NLopt LN_NELDERMEAD, converged tightly (default)
  matlab_fmins,       // the thesis's MATLAB fmins rules and tolerances (fmins.h)
};

struct FitOptions {
  FitMethod method = FitMethod::nlopt_nelder_mead;
  FitWeights weights;
  // NLopt only:
  double initial_step_fraction = 0.05;  // fmins' usual_delta
  double ftol_abs = 1e-14;
  double xtol_rel = 1e-10;
  int max_evaluations = 20000;
  // matlab_fmins only (fmins' defaults, options(2) and options(3)):
  double fmins_tol_x = 1e-4;
  double fmins_tol_f = 1e-4;
};

struct FitResult {
  DimensionalDerivatives derivatives;  // the fitted set (M_delta_e = published)
  LiteralFactors literal_factors;      // of the fitted set
  LiteralFactors target;               // omega, zeta, T_theta2 aimed at (K_theta = 0)
  double cost = 0.0;                   // eq. A.15 at the optimum
  int evaluations = 0;
};

// Cost of eq. A.15 for a derivative set (infinite when omega_sp^2 <= 0 or
// the numerator has no zero).
double fit_cost(const DimensionalDerivatives& d, const LiteralFactors& target, const FitWeights& w = {});

// Throws InputError for non-finite or non-physical targets; NumericalError
// if NLopt fails.
FitResult fit_literal_factors(const PublishedShortPeriod& published, double u0_m_s, const DimensionalDerivatives& start,
                              const FitOptions& options = {});

}  // namespace reckon::airframe
