#pragma once
// Output-error estimation of the short-period stability derivatives from
// flight data (thesis Appendix G.1: pEst; Maine & Iliff, Morelli & Klein).
// Minimises J = 1/2 sum_k e_k^T R^{-1} e_k, e_k = measured - model output
// (model_response.h) by Levenberg-Marquardt (Ceres Solver) with automatic
// derivatives (ceres::Jet) through the exact discretised model; the
// measurement-noise covariance R = (1/N) sum e_k e_k^T is re-estimated
// between solves (the relaxation of Maine & Iliff) until the cost settles.
// Cramer-Rao bounds: the square roots of the diagonal of the inverse Fisher
// information M = sum_k S_k^T R^{-1} S_k, S_k the output sensitivities.
// They are valid for white measurement noise; turbulence (process noise)
// makes residuals coloured and the bounds optimistic (docs/identify.md).
#include <string>
#include <vector>

#include "airframe/aircraft.h"
#include "identify/flight_data.h"
#include "identify/model_response.h"

namespace reckon::identify {

// The candidates, in this order: the five derivatives of the issue, the
// optional Cm_alpha_dot, the output biases and an input time delay; the
// bias of n_z last (added after the others, so that the reports of data
// without n_z keep their order).
enum class Parameter {
  CL_alpha, CL_delta_e, Cm_alpha, Cm_q, Cm_delta_e, Cm_alpha_dot, alpha_bias, q_bias, theta_bias,
  input_delay,  // s, of the airframe's elevator behind the recorded one (model_response.h)
  nz_bias       // g
};
inline constexpr int kParameterCount = 11;

std::string parameter_name(Parameter p);
std::string parameter_unit(Parameter p);  // "1/rad", "rad", "rad/s", "s", "g"
// A comma list of names ("CL_alpha,Cm_q,..."); InputError naming `field`
// and the unknown name. Empty: the default set (the five derivatives and
// the biases measured); the name "default" in a list stands for that set
// (theta_bias in it when theta is measured, nz_bias when n_z is).
std::vector<Parameter> parse_parameter_list(const std::string& text, const std::string& field = "estimate",
                                            bool theta_measured = true, bool nz_measured = false);
std::vector<Parameter> default_parameters(bool theta_measured, bool nz_measured = false);

struct OutputErrorOptions {
  std::vector<Parameter> estimate;  // empty: the five derivatives and the biases measured
  int max_iterations = 100;         // Levenberg-Marquardt, per solve
  int max_noise_updates = 50;       // outer loop on R
  // Relative change of det R between updates at which R has settled: far
  // below what the data can tell (a variance's relative standard error is
  // sqrt(2/N), 0.07 for 400 samples). A deterministic model error (timing,
  // an unmodelled input) makes the relaxation converge only linearly.
  double noise_tolerance = 1e-4;
};

struct EstimatedParameter {
  Parameter parameter;
  double start = 0.0;
  double value = 0.0;
  double cramer_rao_sd = 0.0;  // 0 for a parameter held at its start
  bool estimated = false;
};

struct OutputErrorResult {
  std::vector<EstimatedParameter> parameters;  // every candidate, in enum order
  std::vector<Parameter> estimated;            // the order of `correlation`
  Eigen::MatrixXd correlation;
  Eigen::MatrixXd noise_covariance;  // R, outputs alpha (rad), q (rad/s)[, theta (rad)][, n_z (g)]
  double residual_rms_alpha_rad = 0.0, residual_rms_q_rad_s = 0.0, residual_rms_theta_rad = 0.0,
         residual_rms_nz_g = 0.0;
  int iterations = 0;      // Levenberg-Marquardt steps over all solves
  int noise_updates = 0;   // solves
  bool converged = false;
  airframe::NondimensionalDerivatives derivatives;  // start values with the estimates in
  OutputBiases biases;                               // the estimated (or held) biases
  double input_delay_s = 0.0;
};

// `start` gives mass, geometry, flight condition and the starting values:
// it must be specified by stability derivatives (InputError "aircraft"
// otherwise). InputError for bad data (flight_data.h) or asking for
// theta_bias without theta (nz_bias without n_z); NumericalError when the
// solver does not converge.
OutputErrorResult estimate_output_error(const airframe::Aircraft& start, const FlightData& data,
                                        const OutputErrorOptions& options = {});

// The identified model's response to the data's elevator, biases and delay
// in (the model-versus-measured overlay of thesis Figure G.1).
ModelResponse fitted_response(const airframe::Aircraft& start, const FlightData& data, const OutputErrorResult& result);

}  // namespace reckon::identify
