// Output-error estimation (output_error.h).
#include "identify/output_error.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include "airframe/derivatives.h"
#include "common/error.h"
#include "identify/model_response.h"
#include "identify/output_error_residual.h"

namespace reckon::identify {

namespace {

using Values = ParameterValues;

// Forward-mode derivatives for up to every candidate in one pass.
constexpr int kJetStride = kParameterCount;

Values values_of(const airframe::NondimensionalDerivatives& c, const OutputBiases& b) {
  return {c.CL_alpha, c.CL_delta_e, c.Cm_alpha, c.Cm_q, c.Cm_delta_e, c.Cm_alpha_dot, b.alpha_rad, b.q_rad_s, b.theta_rad,
          0.0, b.nz_g};
}

airframe::NondimensionalDerivatives derivatives_of(const Values& v, airframe::NondimensionalDerivatives c) {
  c.CL_alpha = v[0];
  c.CL_delta_e = v[1];
  c.Cm_alpha = v[2];
  c.Cm_q = v[3];
  c.Cm_delta_e = v[4];
  c.Cm_alpha_dot = v[5];
  return c;  // CD0 stays the aircraft's
}

OutputBiases biases_of(const Values& v) { return {v[6], v[7], v[8], v[10]}; }

Eigen::MatrixXd noise_covariance(const Eigen::MatrixXd& e) {
  Eigen::MatrixXd R = e * e.transpose() / static_cast<double>(e.cols());
  // A floor far below any sensor's noise keeps noise-free data invertible.
  for (Eigen::Index i = 0; i < R.rows(); ++i) R(i, i) += 1e-20;
  return R;
}

}  // namespace

std::string parameter_name(Parameter p) {
  static const char* names[kParameterCount] = {"CL_alpha",   "CL_delta_e", "Cm_alpha", "Cm_q",
                                               "Cm_delta_e", "Cm_alpha_dot", "alpha_bias", "q_bias",
                                               "theta_bias", "input_delay",  "nz_bias"};
  return names[static_cast<int>(p)];
}

std::string parameter_unit(Parameter p) {
  switch (p) {
    case Parameter::alpha_bias:
    case Parameter::theta_bias: return "rad";
    case Parameter::q_bias: return "rad/s";
    case Parameter::input_delay: return "s";
    case Parameter::nz_bias: return "g";
    default: return "1/rad";
  }
}

std::vector<Parameter> default_parameters(bool theta_measured, bool nz_measured) {
  std::vector<Parameter> d{Parameter::CL_alpha,   Parameter::CL_delta_e, Parameter::Cm_alpha, Parameter::Cm_q,
                           Parameter::Cm_delta_e, Parameter::alpha_bias, Parameter::q_bias};
  if (theta_measured) d.push_back(Parameter::theta_bias);
  if (nz_measured) d.push_back(Parameter::nz_bias);
  return d;
}

std::vector<Parameter> parse_parameter_list(const std::string& text, const std::string& field, bool theta_measured,
                                            bool nz_measured) {
  std::vector<Parameter> out;
  if (text.empty()) return out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string name = text.substr(pos, comma - pos);
    bool found = false;
    if (name == "default") {
      for (Parameter q : default_parameters(theta_measured, nz_measured)) out.push_back(q);
      found = true;
    }
    for (int i = 0; i < kParameterCount; ++i)
      if (parameter_name(static_cast<Parameter>(i)) == name) {
        out.push_back(static_cast<Parameter>(i));
        found = true;
      }
    if (!found) {
      std::string known;
      for (int i = 0; i < kParameterCount; ++i) known += (i ? ", " : "") + parameter_name(static_cast<Parameter>(i));
      throw InputError(field, name, "unknown parameter (known: " + known + ")");
    }
    pos = comma + 1;
  }
  return out;
}

OutputErrorResult estimate_output_error(const airframe::Aircraft& start, const FlightData& data,
                                        const OutputErrorOptions& options) {
  if (!start.stability_derivatives || !start.mass_properties || !start.geometry)
    throw InputError("aircraft", start.name,
                     "output-error estimation needs an aircraft given by stability derivatives, mass and geometry");
  validate(data, "data");
  const OutputErrorExperiment ex{start, &data, data.has_theta(), data.has_nz()};
  const int n_out = ex.outputs();

  std::vector<Parameter> estimate = options.estimate;
  if (estimate.empty()) estimate = default_parameters(data.has_theta(), data.has_nz());
  for (std::size_t i = 0; i < estimate.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (estimate[i] == estimate[j]) throw InputError("output_error.estimate", parameter_name(estimate[i]), "named twice");
  if (!data.has_theta())
    for (Parameter p : estimate)
      if (p == Parameter::theta_bias) throw InputError("theta_deg", "absent", "theta_bias needs a theta_deg column");
  if (!data.has_nz())
    for (Parameter p : estimate)
      if (p == Parameter::nz_bias) throw InputError("nz_g", "absent",
                         "nz_bias needs measured n_z: an nz_g column in a CSV (a station session database has "
                         "not recorded it, docs/identify.md)");

  // Biases start at the first sample (the trim the model starts in).
  OutputBiases b0{data.alpha_rad.front(), data.q_rad_s.front(), data.has_theta() ? data.theta_rad.front() : 0.0,
                  data.has_nz() ? data.nz_g.front() : 0.0};
  const Values start_values = values_of(*start.stability_derivatives, b0);
  Values v = start_values;
  std::vector<int> free_index;
  for (Parameter p : estimate) free_index.push_back(static_cast<int>(p));

  // R starts as the outputs' own variances, so that each counts alike.
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n_out, n_out);
  {
    const Eigen::MatrixXd e = ex.error_matrix(v);
    const Eigen::VectorXd mean = e.rowwise().mean();
    for (int i = 0; i < n_out; ++i) R(i, i) = (e.row(i).array() - mean(i)).square().mean() + 1e-20;
  }

  OutputErrorResult result;
  std::vector<double> p(free_index.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = v[static_cast<std::size_t>(free_index[i])];
  ceres::Solver::Summary summary;
  std::unique_ptr<ceres::Problem> problem;
  for (int update = 0; update < options.max_noise_updates; ++update) {
    const Eigen::MatrixXd L = R.llt().matrixL();
    auto* functor = new WeightedOutputError{
        &ex, v, free_index, L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n_out, n_out))};
    // Automatic derivatives through the exact discretisation (the input
    // delay's too, through its fraction of a sample: model_response.h).
    auto* cost = new ceres::DynamicAutoDiffCostFunction<WeightedOutputError, kJetStride>(functor);
    for (std::size_t i = 0; i < p.size(); ++i) cost->AddParameterBlock(1);
    cost->SetNumResiduals(functor->residual_count());
    problem = std::make_unique<ceres::Problem>();
    std::vector<double*> blocks;
    for (double& x : p) blocks.push_back(&x);
    problem->AddResidualBlock(cost, nullptr, blocks);

    ceres::Solver::Options opts;
    opts.linear_solver_type = ceres::DENSE_QR;
    opts.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    opts.max_num_iterations = options.max_iterations;
    opts.function_tolerance = 1e-12;
    opts.parameter_tolerance = 1e-12;
    opts.gradient_tolerance = 1e-14;
    ceres::Solve(opts, problem.get(), &summary);
    result.iterations += static_cast<int>(summary.iterations.size()) - 1;
    result.noise_updates = update + 1;
    if (summary.termination_type != ceres::CONVERGENCE)
      throw NumericalError("output-error estimation: Levenberg-Marquardt did not converge (" + summary.message + ")");
    // Settled when R no longer changes, or when the estimates did not move
    // under the last R (noise-free data: R is round-off and its determinant
    // wanders while the parameters stay put).
    double step = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      double& vi = v[static_cast<std::size_t>(free_index[i])];
      step = std::max(step, std::abs(p[i] - vi) / std::max(std::abs(vi), 1e-3));
      vi = p[i];
    }
    const Eigen::MatrixXd R_new = noise_covariance(ex.error_matrix(v));
    const double change = std::abs(R_new.determinant() - R.determinant()) / R.determinant();
    R = R_new;
    if (change < options.noise_tolerance || (update > 0 && step < 1e-9)) {
      result.converged = true;
      break;
    }
  }
  if (!result.converged)
    // Seen when the residuals are a systematic misfit rather than noise: the
    // weights chase it and the parameters wander (simulate's CSV without
    // input_delay, whose elevator of row k acts from t_k+1, docs/sim.md).
    throw NumericalError("output-error estimation: the noise covariance did not settle in " +
                         std::to_string(options.max_noise_updates) +
                         " updates (the residuals look systematic, not noise: if the response lags or leads the "
                         "elevator, estimate input_delay too)");

  // Cramer-Rao bounds from the last solve, whose weights are the settled R.
  const auto n_free = static_cast<Eigen::Index>(p.size());
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(n_free, n_free, std::nan(""));
  {
    ceres::Covariance::Options copts;
    copts.algorithm_type = ceres::DENSE_SVD;
    ceres::Covariance covariance(copts);
    std::vector<const double*> blocks;
    for (const double& x : p) blocks.push_back(&x);
    std::vector<std::pair<const double*, const double*>> pairs;
    for (const double* a : blocks)
      for (const double* b : blocks) pairs.emplace_back(a, b);
    if (covariance.Compute(pairs, problem.get())) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n_free, n_free);
      covariance.GetCovarianceMatrix(blocks, c.data());
      cov = c;
    }
    // Otherwise the information matrix is singular: some combination of the
    // parameters has no effect on the outputs, and the bounds are infinite.
  }

  result.estimated = estimate;
  result.correlation.resize(n_free, n_free);
  for (Eigen::Index i = 0; i < n_free; ++i)
    for (Eigen::Index j = 0; j < n_free; ++j) result.correlation(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
  for (int i = 0; i < kParameterCount; ++i) {
    EstimatedParameter e{static_cast<Parameter>(i), start_values[static_cast<std::size_t>(i)],
                         v[static_cast<std::size_t>(i)], 0.0, false};
    for (Eigen::Index j = 0; j < n_free; ++j)
      if (free_index[static_cast<std::size_t>(j)] == i) {
        e.estimated = true;
        e.cramer_rao_sd = std::isfinite(cov(j, j)) ? std::sqrt(cov(j, j)) : std::numeric_limits<double>::infinity();
      }
    if (i == static_cast<int>(Parameter::theta_bias) && !data.has_theta()) continue;
    if (i == static_cast<int>(Parameter::nz_bias) && !data.has_nz()) continue;
    result.parameters.push_back(e);
  }
  const Eigen::MatrixXd e = ex.error_matrix(v);
  result.noise_covariance = R;
  result.residual_rms_alpha_rad = std::sqrt(e.row(0).squaredNorm() / static_cast<double>(e.cols()));
  result.residual_rms_q_rad_s = std::sqrt(e.row(1).squaredNorm() / static_cast<double>(e.cols()));
  const auto rms = [&](Eigen::Index row) { return std::sqrt(e.row(row).squaredNorm() / static_cast<double>(e.cols())); };
  if (ex.theta) result.residual_rms_theta_rad = rms(2);
  if (ex.nz) result.residual_rms_nz_g = rms(ex.theta ? 3 : 2);
  result.derivatives = derivatives_of(v, *start.stability_derivatives);
  result.biases = biases_of(v);
  result.input_delay_s = v[9];
  return result;
}

ModelResponse fitted_response(const airframe::Aircraft& start, const FlightData& data, const OutputErrorResult& r) {
  RECKON_DEMAND(start.mass_properties && start.geometry, "fitted_response needs the aircraft the estimate started from");
  const airframe::DimensionalDerivatives d =
      airframe::dimensional_derivatives(r.derivatives, *start.mass_properties, *start.geometry, start.flight_condition);
  return model_response(d, data.elevator_rad, data.dt_s(), r.biases, r.input_delay_s);
}

}  // namespace reckon::identify
