// The output-error model's n_z output against closed forms, the fit with
// n_z measured, and the automatic Jacobian against central differences.
#include "identify/model_response.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>

#include "airframe/catalogue.h"
#include "airframe/units.h"
#include "common/error.h"
#include "identify/flight_test.h"
#include "identify/output_error.h"
#include "identify/output_error_residual.h"

namespace reckon::identify {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

airframe::Aircraft uav() { return airframe::load_catalogue_aircraft("utility-uav"); }

airframe::DimensionalDerivatives uav_dimensional() {
  const airframe::Aircraft a = uav();
  return airframe::dimensional_derivatives(*a.stability_derivatives, *a.mass_properties, *a.geometry, a.flight_condition);
}

TEST(ModelResponseNz, StepElevatorJumpsThenSettlesToTheSteadyPullUp) {
  // An elevator step de at t = 0.5 s. At the step n_z jumps by the direct
  // lift alone, -Z_delta_e de / g (x is still trim); in the steady state
  // alpha_dot = 0, so n_z = (u0/g) q_ss with q_ss/de = N_sp(0)/Delta_sp(0) =
  // ((M_alpha Z_delta_e - M_delta_e Z_alpha)/u0) / (Z_alpha M_q/u0 - M_alpha)
  // (eq. A.3, A.13; M_alpha_dot = 0 for the UAV).
  const airframe::DimensionalDerivatives d = uav_dimensional();
  ASSERT_EQ(d.M_alpha_dot_per_s, 0.0);
  const double dt = 0.01, de = -1.0 * kDeg, g = airframe::units::g_m_s2, u0 = d.u0_m_s;
  std::vector<double> u(1001, 0.0);
  for (std::size_t k = 50; k < u.size(); ++k) u[k] = de;
  const ModelResponse r = model_response(d, u, dt);
  EXPECT_NEAR(r.nz_g[49], 0.0, 1e-15);
  EXPECT_NEAR(r.nz_g[50], -d.Z_delta_e_m_s2 * de / g, 1e-14);
  const double q_ss = de * ((d.M_alpha_per_s2 * d.Z_delta_e_m_s2 - d.M_delta_e_per_s2 * d.Z_alpha_m_s2) / u0) /
                      (d.Z_alpha_m_s2 * d.M_q_per_s / u0 - d.M_alpha_per_s2);
  EXPECT_NEAR(r.q_rad_s.back(), q_ss, 1e-9 * std::abs(q_ss));
  EXPECT_NEAR(r.nz_g.back(), u0 / g * q_ss, 1e-9 * std::abs(u0 / g * q_ss));
  EXPECT_GT(r.nz_g.back(), 0.0);  // trailing edge up: a pull-up, positive g
  // In the transient, n_z = (u0/g)(q - alpha_dot) with alpha_dot from the
  // samples (central difference, O(dt^2)) wherever the elevator is steady.
  for (std::size_t k = 60; k < 300; k += 7) {
    const double alpha_dot = (r.alpha_rad[k + 1] - r.alpha_rad[k - 1]) / (2 * dt);
    EXPECT_NEAR(r.nz_g[k], u0 / g * (r.q_rad_s[k] - alpha_dot), 2e-3 * std::abs(r.nz_g.back())) << k;
  }
}

TEST(ModelResponseNz, ContinuousInTheInputDelay) {
  // Across a multiple of the sample time the fractional-delay step and the
  // interpolated direct term meet: tau = 2 dt -/+ 1e-9 give the same outputs.
  const airframe::DimensionalDerivatives d = uav_dimensional();
  SimulatedFlight f;
  f.input = {InputShape::three_two_one_one, 2.0 * kDeg, 0.3, 1.0};
  f.duration_s = 5.0;
  const FlightData data = fly_identification_input(uav(), f);
  const double dt = data.dt_s();
  const ModelResponse below = model_response(d, data.elevator_rad, dt, {}, 2 * dt - 1e-9);
  const ModelResponse above = model_response(d, data.elevator_rad, dt, {}, 2 * dt + 1e-9);
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < below.nz_g.size(); ++k) {
    worst = std::max(worst, std::abs(below.nz_g[k] - above.nz_g[k]));
    peak = std::max(peak, std::abs(below.nz_g[k]));
  }
  EXPECT_LT(worst, 1e-6 * peak);
}

// Noise-free data from sim's Plant (alpha, q, theta) with the model's n_z.
FlightData flight_with_nz(double input_delay_s) {
  const airframe::Aircraft ac = uav();
  SimulatedFlight f;
  f.input = {InputShape::doublet, 2.0 * kDeg, 0.3, 1.0};
  f.duration_s = 6.0;
  FlightData data = fly_identification_input(ac, f);
  data.nz_g = model_response(uav_dimensional(), data.elevator_rad, data.dt_s(), {0, 0, 0, 1.0}, input_delay_s).nz_g;
  return data;
}

TEST(OutputErrorNz, NoiseFreeDataWithNzRecoversTheTruth) {
  const airframe::Aircraft ac = uav();
  const FlightData data = flight_with_nz(0.0);
  airframe::Aircraft start = ac;
  auto& c = *start.stability_derivatives;
  c.CL_alpha *= 1.3;
  c.CL_delta_e *= 0.7;
  c.Cm_alpha = -0.1;
  c.Cm_q *= 0.6;
  c.Cm_delta_e *= 1.25;
  const OutputErrorResult r = estimate_output_error(start, data);
  ASSERT_TRUE(r.converged);
  const auto& t = *ac.stability_derivatives;
  EXPECT_NEAR(r.derivatives.CL_alpha, t.CL_alpha, 1e-6 * std::abs(t.CL_alpha));
  EXPECT_NEAR(r.derivatives.CL_delta_e, t.CL_delta_e, 1e-6);
  EXPECT_NEAR(r.derivatives.Cm_alpha, t.Cm_alpha, 1e-6);
  EXPECT_NEAR(r.derivatives.Cm_q, t.Cm_q, 1e-6 * std::abs(t.Cm_q));
  EXPECT_NEAR(r.derivatives.Cm_delta_e, t.Cm_delta_e, 1e-6 * std::abs(t.Cm_delta_e));
  EXPECT_NEAR(r.biases.nz_g, 1.0, 1e-9);  // level trim: the accelerometer's 1 g
  EXPECT_LT(r.residual_rms_nz_g, 1e-8);
  bool reported = false;
  for (const auto& p : r.parameters) reported = reported || (p.parameter == Parameter::nz_bias && p.estimated);
  EXPECT_TRUE(reported);
}

TEST(OutputErrorNz, NzBiasNeedsNz) {
  SimulatedFlight f;
  f.input = {InputShape::doublet, 2.0 * kDeg, 0.3, 1.0};
  const FlightData d = fly_identification_input(uav(), f);
  OutputErrorOptions o;
  o.estimate = {Parameter::Cm_q, Parameter::nz_bias};
  EXPECT_THROW(estimate_output_error(uav(), d, o), InputError);
}

TEST(OutputErrorJacobian, AutomaticEqualsCentralDifferences) {
  // Every candidate free (n_z measured, an input delay inside a sample so
  // the derivative in tau is smooth there), at a point off the truth.
  const airframe::Aircraft ac = uav();
  const FlightData data = flight_with_nz(0.013);
  const OutputErrorExperiment ex{ac, &data, true, true};
  ParameterValues v{};
  const auto& c = *ac.stability_derivatives;
  v = {c.CL_alpha * 1.1, c.CL_delta_e * 0.9, -0.2, c.Cm_q * 0.8, c.Cm_delta_e * 1.1, -3.0, 0.001, -0.002, 0.003,
       0.011, 0.95};
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(4, 4);
  W.diagonal() << 1 / (0.1 * kDeg), 1 / (0.3 * kDeg), 1 / (0.1 * kDeg), 1 / 0.01;
  W(1, 0) = 30.0;  // a correlated R
  std::vector<int> all;
  for (int i = 0; i < kParameterCount; ++i) all.push_back(i);
  std::vector<double> p(v.begin(), v.end());
  std::vector<double*> blocks;
  for (double& x : p) blocks.push_back(&x);

  ceres::DynamicAutoDiffCostFunction<WeightedOutputError, kParameterCount> ad(
      new WeightedOutputError{&ex, v, all, W});
  ceres::NumericDiffOptions nd_options;
  nd_options.relative_step_size = 1e-6;
  ceres::DynamicNumericDiffCostFunction<WeightedOutputError, ceres::CENTRAL> nd(
      new WeightedOutputError{&ex, v, all, W}, ceres::TAKE_OWNERSHIP, nd_options);
  const int n_res = WeightedOutputError{&ex, v, all, W}.residual_count();
  for (auto* f : {static_cast<ceres::DynamicCostFunction*>(&ad), static_cast<ceres::DynamicCostFunction*>(&nd)}) {
    for (int i = 0; i < kParameterCount; ++i) f->AddParameterBlock(1);
    f->SetNumResiduals(n_res);
  }
  std::vector<double> r_ad(static_cast<std::size_t>(n_res)), r_nd(static_cast<std::size_t>(n_res));
  std::vector<std::vector<double>> j_ad(kParameterCount, std::vector<double>(static_cast<std::size_t>(n_res)));
  std::vector<std::vector<double>> j_nd = j_ad;
  std::vector<double*> ja, jn;
  for (int i = 0; i < kParameterCount; ++i) {
    ja.push_back(j_ad[static_cast<std::size_t>(i)].data());
    jn.push_back(j_nd[static_cast<std::size_t>(i)].data());
  }
  ASSERT_TRUE(ad.Evaluate(blocks.data(), r_ad.data(), ja.data()));
  ASSERT_TRUE(nd.Evaluate(blocks.data(), r_nd.data(), jn.data()));
  for (std::size_t i = 0; i < r_ad.size(); ++i) ASSERT_NEAR(r_ad[i], r_nd[i], 1e-12 * (1 + std::abs(r_nd[i])));
  for (int i = 0; i < kParameterCount; ++i) {
    SCOPED_TRACE(parameter_name(static_cast<Parameter>(i)));
    const auto& a = j_ad[static_cast<std::size_t>(i)];
    const auto& n = j_nd[static_cast<std::size_t>(i)];
    double scale = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      scale = std::max(scale, std::abs(a[k]));
      diff = std::max(diff, std::abs(a[k] - n[k]));
    }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(diff, 1e-6 * scale) << diff << " of " << scale;
  }
}

}  // namespace
}  // namespace reckon::identify
