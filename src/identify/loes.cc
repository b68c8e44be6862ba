// LOES fit (loes.h): Levenberg-Marquardt (Ceres, automatic derivatives) on
// the mismatch residuals from a grid of starts.
#include "identify/loes.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.h"
#include "lti/frequency_response.h"
#include "lti/transfer_function.h"

namespace reckon::identify {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// p = [K in dB, 1/T_theta2, zeta_sp, omega_sp, tau_e]. Gain and phase of the
// LOES at w as the sums of its factors' gains and angles.
template <typename T>
void loes_gain_phase(const T* p, LoesForm form, double w, T& gain_db, T& phase_deg) {
  using std::atan2;
  using std::log;
  const double ln10 = std::log(10.0);
  const T& k_db = p[0];
  const T& inv_T2 = p[1];
  const T& zeta = p[2];
  const T& wn = p[3];
  const T& tau = p[4];
  const T re = wn * wn - w * w, im = 2.0 * zeta * wn * w;
  gain_db = k_db + 10.0 * log(inv_T2 * inv_T2 + w * w) / ln10 - 10.0 * log(re * re + im * im) / ln10;
  phase_deg = kDeg * (atan2(T(w), inv_T2) - atan2(im, re) - w * tau);
  if (form == LoesForm::pitch_attitude) {
    gain_db -= 20.0 * std::log10(w);
    phase_deg -= 90.0;
  }
}

struct MismatchResidual {
  std::vector<FrequencyPoint> target;
  LoesForm form;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    // 0.5 sum r^2 = M / 2: the residuals carry the cost's own weights.
    const double n = static_cast<double>(target.size());
    const double wg = std::sqrt(20.0 / n), wp = std::sqrt(20.0 / n * kMismatchPhaseWeight);
    for (std::size_t i = 0; i < target.size(); ++i) {
      T g, ph;
      loes_gain_phase(p, form, target[i].w_rad_s, g, ph);
      r[2 * i] = wg * (target[i].gain_db - g);
      r[2 * i + 1] = wp * (target[i].phase_deg - ph);
    }
    return true;
  }
};

Loes from_parameters(const std::array<double, 5>& p) {
  Loes l;
  l.K = std::pow(10.0, p[0] / 20.0);
  l.T_theta2_s = p[1] > 0.0 ? 1.0 / p[1] : std::numeric_limits<double>::infinity();
  l.zeta_sp = p[2];
  l.omega_sp_rad_s = p[3];
  l.tau_e_s = p[4];
  return l;
}

std::array<double, 5> to_parameters(const Loes& l) {
  return {20.0 * std::log10(l.K), 1.0 / l.T_theta2_s, l.zeta_sp, l.omega_sp_rad_s, l.tau_e_s};
}

}  // namespace

LoesForm parse_loes_form(const std::string& text, const std::string& field) {
  if (text == "theta") return LoesForm::pitch_attitude;
  if (text == "q") return LoesForm::pitch_rate;
  throw InputError(field, text, "must be theta or q");
}

std::string to_string(LoesForm form) { return form == LoesForm::pitch_attitude ? "theta" : "q"; }

FrequencyPoint loes_response(const Loes& loes, LoesForm form, double w_rad_s) {
  const auto p = to_parameters(loes);
  FrequencyPoint f{w_rad_s, 0.0, 0.0};
  loes_gain_phase(p.data(), form, w_rad_s, f.gain_db, f.phase_deg);
  return f;
}

lti::StateSpace loes_model(const Loes& loes, LoesForm form) {
  lti::TransferFunction tf;
  tf.num = lti::Vector{{loes.K, loes.K / loes.T_theta2_s}};
  const double a1 = 2.0 * loes.zeta_sp * loes.omega_sp_rad_s, a0 = loes.omega_sp_rad_s * loes.omega_sp_rad_s;
  tf.den = form == LoesForm::pitch_attitude ? lti::Vector{{1.0, a1, a0, 0.0}} : lti::Vector{{1.0, a1, a0}};
  tf.delay_s = loes.tau_e_s;
  lti::StateSpace sys = lti::to_state_space(tf);
  sys.set_delay_s(loes.tau_e_s);
  return sys;
}

LoesFit fit_loes(const lti::StateSpace& sys, LoesForm form, const LoesOptions& options) {
  const std::vector<double> w = log_spaced(options.w_min_rad_s, options.w_max_rad_s, options.points);
  const lti::Bode b = lti::bode(sys, w);
  std::vector<FrequencyPoint> hos(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    hos[i] = {w[i], b.mag_db[i], b.phase_deg[i]};
    if (form == LoesForm::pitch_rate) {  // q = s theta
      hos[i].gain_db += 20.0 * std::log10(w[i]);
      hos[i].phase_deg += 90.0;
    }
  }
  // The LOES starts near -90 deg (theta) or 0 deg (q) at low frequency;
  // bring the HOS's unwrapped phase to the same branch.
  const double nominal = form == LoesForm::pitch_attitude ? -90.0 : 0.0;
  const double shift = -360.0 * std::round((hos.front().phase_deg - nominal) / 360.0);
  for (auto& f : hos) f.phase_deg += shift;

  LoesFit best;
  best.form = form;
  best.mismatch = std::numeric_limits<double>::infinity();
  for (double wn : {0.5, 1.0, 2.0, 4.0, 8.0})
    for (double zeta : {0.3, 0.7, 1.5})
      for (double inv_T2 : {0.3, 1.0, 3.0})
        for (double tau : {0.0, 0.1}) {
          std::array<double, 5> p{0.0, inv_T2, zeta, wn, tau};
          // The best gain for the other four is the mean gain difference.
          double dg = 0.0;
          for (const auto& f : hos) {
            double g = 0.0, ph = 0.0;
            loes_gain_phase(p.data(), form, f.w_rad_s, g, ph);
            dg += f.gain_db - g;
          }
          p[0] = dg / static_cast<double>(hos.size());

          ceres::Problem problem;
          auto* cost = new ceres::AutoDiffCostFunction<MismatchResidual, ceres::DYNAMIC, 5>(
              new MismatchResidual{hos, form}, static_cast<int>(2 * hos.size()));
          problem.AddResidualBlock(cost, nullptr, p.data());
          problem.SetParameterLowerBound(p.data(), 1, 0.0);    // 1/T_theta2 >= 0
          problem.SetParameterLowerBound(p.data(), 2, 0.0);    // zeta >= 0 keeps the angle continuous
          problem.SetParameterLowerBound(p.data(), 3, 1e-3);   // omega_sp > 0
          problem.SetParameterUpperBound(p.data(), 3, 1e3);
          problem.SetParameterLowerBound(p.data(), 4, 0.0);    // a delay, not a lead
          problem.SetParameterUpperBound(p.data(), 4, 5.0);
          ceres::Solver::Options opts;
          opts.linear_solver_type = ceres::DENSE_QR;
          opts.max_num_iterations = 200;
          opts.function_tolerance = 1e-14;
          opts.parameter_tolerance = 1e-12;
          opts.gradient_tolerance = 1e-14;
          ceres::Solver::Summary summary;
          ceres::Solve(opts, &problem, &summary);
          if (!summary.IsSolutionUsable()) continue;
          const double m = 2.0 * summary.final_cost;
          if (m < best.mismatch) {
            best.mismatch = m;
            best.loes = from_parameters(p);
            best.converged = summary.termination_type == ceres::CONVERGENCE;
          }
        }
  if (!std::isfinite(best.mismatch)) throw NumericalError("LOES fit: no start converged");
  best.higher_order = hos;
  best.lower_order.reserve(w.size());
  for (double wi : w) best.lower_order.push_back(loes_response(best.loes, form, wi));
  best.mismatch = mismatch_cost(best.higher_order, best.lower_order);
  return best;
}

}  // namespace reckon::identify
