#include "airframe/literal_factor_fit.h"

#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <vector>

#include "airframe/fmins.h"
#include "airframe/units.h"
#include "airframe/validate.h"
#include "common/error.h"

namespace reckon::airframe {

namespace {

// stab_dir of navion.m: [M_q, M_alpha_dot, Z_alpha, M_alpha, Z_delta_e].
std::vector<double> to_vector(const DimensionalDerivatives& d) {
  return {d.M_q_per_s, d.M_alpha_dot_per_s, d.Z_alpha_m_s2, d.M_alpha_per_s2, d.Z_delta_e_m_s2};
}

DimensionalDerivatives from_vector(const std::vector<double>& x, double u0_m_s, double M_delta_e) {
  DimensionalDerivatives d;
  d.u0_m_s = u0_m_s;
  d.M_q_per_s = x[0];
  d.M_alpha_dot_per_s = x[1];
  d.Z_alpha_m_s2 = x[2];
  d.M_alpha_per_s2 = x[3];
  d.Z_delta_e_m_s2 = x[4];
  d.M_delta_e_per_s2 = M_delta_e;
  return d;
}

struct Problem {
  double u0_m_s;
  double M_delta_e;
  LiteralFactors target;
  FitWeights weights;
  int evaluations = 0;
};

double objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  return fit_cost(from_vector(x, p->u0_m_s, p->M_delta_e), p->target, p->weights);
}

}  // namespace

double navion_true_airspeed_m_s(double kias, double tas_factor) {
  if (!(kias > 0) || !(tas_factor > 0) || !std::isfinite(kias) || !std::isfinite(tas_factor))
    throw InputError("airspeed_kias", format_number(kias), "must be a positive airspeed with a positive TAS factor");
  return kias * units::ft_per_nmi_thesis / 3600.0 / std::sqrt(tas_factor) * units::m_per_ft;
}

double T_theta2_from_nz_alpha(double u0_m_s, double nz_alpha_g_per_rad) {
  require_positive(u0_m_s, "airspeed");
  require_positive(nz_alpha_g_per_rad, "nz_alpha");
  return u0_m_s / units::g_m_s2 / nz_alpha_g_per_rad;  // eq. A.12
}

DimensionalDerivatives navion_start(double u0_m_s, double density_kg_m3) {
  require_positive(u0_m_s, "airspeed");
  require_positive(density_kg_m3, "density");
  NondimensionalDerivatives c;
  c.CL_alpha = 4.44;
  c.CD0 = 0.05;
  c.CL_delta_e = 0.355;  // Z_delta_e = Cz_delta_e Q S / m with Cz_delta_e = -0.355
  c.Cm_alpha = -0.683;
  c.Cm_alpha_dot = -4.36;
  c.Cm_q = -9.96;
  c.Cm_delta_e = 0.0;
  const double ft = units::m_per_ft;
  const MassProperties mass{2750.0 / units::g_thesis_ft_s2 * units::kg_per_slug, 3000.0 * units::kg_m2_per_slug_ft2};
  const Geometry geometry{184.0 * ft * ft, 5.7 * ft, 33.4 * ft};
  const FlightCondition flight{u0_m_s, 0.5 * density_kg_m3 * u0_m_s * u0_m_s};
  return dimensional_derivatives(c, mass, geometry, flight);
}

double fit_cost(const DimensionalDerivatives& d, const LiteralFactors& target, const FitWeights& w) {
  const ShortPeriodPolynomials p = short_period_polynomials(d);
  if (!(p.den_s0 > 0.0) || p.num_s0 == 0.0 || !std::isfinite(p.num_s1 / p.num_s0))
    return std::numeric_limits<double>::infinity();
  const double omega = std::sqrt(p.den_s0);       // A.13
  const double zeta = p.den_s1 / (2.0 * omega);   // A.14
  const double T = p.num_s1 / p.num_s0;           // A.3 ratio
  const double e_w = omega - target.omega_sp_rad_s, e_z = zeta - target.zeta_sp, e_t = T - target.T_theta2_s;
  return w.omega * e_w * e_w + w.zeta * e_z * e_z + w.T_theta2 * e_t * e_t;  // A.15
}

FitResult fit_literal_factors(const PublishedShortPeriod& published, double u0_m_s, const DimensionalDerivatives& start,
                              const FitOptions& options) {
  require_finite(published.M_delta_e_per_s2, "M_delta_e");
  require_positive(published.omega_sp_rad_s, "omega_sp_rad_s");
  require_positive(published.zeta_sp, "zeta_sp");
  require_positive(u0_m_s, "airspeed");
  validate(start, "start");

  Problem problem{u0_m_s, published.M_delta_e_per_s2, {}, options.weights};
  problem.target.omega_sp_rad_s = published.omega_sp_rad_s;
  problem.target.zeta_sp = published.zeta_sp;
  problem.target.T_theta2_s = T_theta2_from_nz_alpha(u0_m_s, published.nz_alpha_g_per_rad);

  std::vector<double> x = to_vector(start);
  std::vector<double> step(x.size());
  for (size_t i = 0; i < x.size(); ++i)
    step[i] = x[i] != 0.0 ? options.initial_step_fraction * std::abs(x[i]) : 0.00025;  // fmins' zero_term_delta

  double cost = 0.0;
  if (options.method == FitMethod::matlab_fmins) {
    // fmins' tol_x is absolute, so run it in the thesis's units (Z terms in
    // ft/s^2) to follow the same path.
    const std::vector<double> to_thesis{1.0, 1.0, 1.0 / units::m_per_ft, 1.0, 1.0 / units::m_per_ft};
    std::vector<double> x_thesis(x.size());
    for (size_t i = 0; i < x.size(); ++i) x_thesis[i] = x[i] * to_thesis[i];
    const auto res = fmins(
        [&](const std::vector<double>& v) {
          std::vector<double> si(v.size()), unused;
          for (size_t i = 0; i < v.size(); ++i) si[i] = v[i] / to_thesis[i];
          return objective(si, unused, &problem);
        },
        x_thesis, options.fmins_tol_x, options.fmins_tol_f);
    for (size_t i = 0; i < x.size(); ++i) x[i] = res.x[i] / to_thesis[i];
    cost = res.f;
  } else {
    nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(x.size()));
    opt.set_min_objective(objective, &problem);
    opt.set_initial_step(step);
    opt.set_ftol_abs(options.ftol_abs);
    opt.set_xtol_rel(options.xtol_rel);
    opt.set_maxeval(options.max_evaluations);
    // NLopt reports its own failures (round-off limited, a generic failure,
    // a forced stop) as std::runtime_error; reckon's errors from the
    // objective pass through as they are, and a logic error (a bad argument,
    // a bug) is not reported as a failed fit.
    try {
      opt.optimize(x, cost);
    } catch (const InputError&) {
      throw;
    } catch (const NumericalError&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw NumericalError(std::string("literal-factor fit (NLopt Nelder-Mead) failed: ") + e.what());
    }
  }

  FitResult r;
  r.derivatives = from_vector(x, u0_m_s, published.M_delta_e_per_s2);
  r.literal_factors = literal_factors(r.derivatives);
  r.target = problem.target;
  r.cost = cost;
  r.evaluations = problem.evaluations;
  return r;
}

}  // namespace reckon::airframe
