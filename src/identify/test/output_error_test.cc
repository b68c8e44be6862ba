// Output-error estimation of the Utility UAV from simulated identification
// flights (sim's Plant with turbulence and sensor noise).
#include "identify/output_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "identify/flight_test.h"

namespace reckon::identify {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

airframe::Aircraft uav() { return airframe::load_catalogue_aircraft("utility-uav"); }

// The starting values a flight-test engineer would have: 20-40 % off.
airframe::Aircraft perturbed(airframe::Aircraft a) {
  auto& c = *a.stability_derivatives;
  c.CL_alpha *= 1.3;
  c.CL_delta_e *= 0.7;
  c.Cm_alpha = -0.1;
  c.Cm_q *= 0.6;
  c.Cm_delta_e *= 1.25;
  return a;
}

double truth(const airframe::NondimensionalDerivatives& c, Parameter p) {
  switch (p) {
    case Parameter::CL_alpha: return c.CL_alpha;
    case Parameter::CL_delta_e: return c.CL_delta_e;
    case Parameter::Cm_alpha: return c.Cm_alpha;
    case Parameter::Cm_q: return c.Cm_q;
    case Parameter::Cm_delta_e: return c.Cm_delta_e;
    default: return 0.0;
  }
}

const EstimatedParameter& find(const OutputErrorResult& r, Parameter p) {
  for (const auto& e : r.parameters)
    if (e.parameter == p) return e;
  throw std::logic_error("parameter not reported");
}

constexpr Parameter kDerivatives[] = {Parameter::CL_alpha, Parameter::CL_delta_e, Parameter::Cm_alpha, Parameter::Cm_q,
                                      Parameter::Cm_delta_e};

SimulatedFlight noisy_flight(InputShape shape, std::uint64_t seed) {
  SimulatedFlight f;
  f.input = {shape, 2.0 * kDeg, 0.3, 1.0};
  f.duration_s = 8.0;
  f.sample_hz = 50.0;
  f.noise_alpha_rad = 0.1 * kDeg;
  f.noise_q_rad_s = 0.3 * kDeg;
  f.noise_theta_rad = 0.1 * kDeg;
  f.turbulence.kind = airframe::TurbulenceKind::dryden;
  f.turbulence.sigma_w_m_s = 0.05;  // light: the residuals stay nearly white
  f.seed = seed;
  return f;
}

TEST(OutputError, NoiseFreeDataRecoversTheTruthToSolverTolerance) {
  const airframe::Aircraft ac = uav();
  SimulatedFlight f;
  f.input = {InputShape::doublet, 2.0 * kDeg, 0.3, 1.0};
  f.duration_s = 6.0;
  const FlightData data = fly_identification_input(ac, f);
  const OutputErrorResult r = estimate_output_error(perturbed(ac), data);
  EXPECT_TRUE(r.converged);
  for (Parameter p : kDerivatives) {
    const double t = truth(*ac.stability_derivatives, p);
    SCOPED_TRACE(parameter_name(p));
    EXPECT_NEAR(find(r, p).value, t, 1e-6 * std::max(1.0, std::abs(t)));
    EXPECT_TRUE(find(r, p).estimated);
  }
  EXPECT_LT(r.residual_rms_q_rad_s, 1e-8);
}

TEST(OutputError, InputTimeDelayOfEitherSignIsEstimated) {
  // The airframe feels the elevator 30 ms before it is recorded (1.5
  // samples, tau = -0.03 s) or 14 ms after (0.7 samples): flown at 500 Hz
  // with the pulses shifted by tau, kept at 50 Hz with the unshifted
  // elevator. The fractional ZOH delay of model_response.h recovers tau and
  // the derivatives exactly.
  const airframe::Aircraft ac = uav();
  SimulatedFlight f;
  f.input = {InputShape::three_two_one_one, 2.0 * kDeg, 0.3, 1.0};
  f.duration_s = 6.0;
  const FlightData recorded = fly_identification_input(ac, f);  // 50 Hz
  for (double tau : {-0.03, 0.014}) {
    SCOPED_TRACE(tau);
    SimulatedFlight g = f;
    g.sample_hz = 500.0;
    g.input.start_s = f.input.start_s + tau;
    const FlightData fast = fly_identification_input(ac, g);
    FlightData data = recorded;
    for (std::size_t k = 0; k < data.t_s.size(); ++k) {
      data.alpha_rad[k] = fast.alpha_rad[10 * k];
      data.q_rad_s[k] = fast.q_rad_s[10 * k];
      data.theta_rad[k] = fast.theta_rad[10 * k];
    }
    OutputErrorOptions o;
    o.estimate = parse_parameter_list("default,input_delay");
    const OutputErrorResult r = estimate_output_error(perturbed(ac), data, o);
    EXPECT_NEAR(find(r, Parameter::input_delay).value, tau, 1e-7);
    for (Parameter p : kDerivatives)
      EXPECT_NEAR(find(r, p).value, truth(*ac.stability_derivatives, p), 1e-5) << parameter_name(p);
  }
}

TEST(OutputError, TruthWithinTwoCramerRaoBoundsInMostNoisyRuns) {
  // 10 seeds x 5 derivatives: for white measurement noise 95 % of estimates
  // lie within 2 bounds; light turbulence colours the residuals a little.
  const airframe::Aircraft ac = uav();
  int inside = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const FlightData data = fly_identification_input(ac, noisy_flight(InputShape::doublet, seed));
    const OutputErrorResult r = estimate_output_error(perturbed(ac), data);
    for (Parameter p : kDerivatives) {
      const EstimatedParameter& e = find(r, p);
      ASSERT_GT(e.cramer_rao_sd, 0.0);
      inside += std::abs(e.value - truth(*ac.stability_derivatives, p)) <= 2.0 * e.cramer_rao_sd;
      ++total;
    }
  }
  EXPECT_GE(inside, 40) << inside << " of " << total;
}

TEST(OutputError, BoundsShrinkWithTheRicherInput) {
  // Same amplitude and pulse width: the 3-2-1-1 puts more energy over a
  // wider band than the doublet, so every Cramer-Rao bound is smaller.
  const airframe::Aircraft ac = uav();
  const OutputErrorResult d =
      estimate_output_error(perturbed(ac), fly_identification_input(ac, noisy_flight(InputShape::doublet, 3)));
  const OutputErrorResult m =
      estimate_output_error(perturbed(ac), fly_identification_input(ac, noisy_flight(InputShape::three_two_one_one, 3)));
  for (Parameter p : kDerivatives) {
    SCOPED_TRACE(parameter_name(p));
    EXPECT_LT(find(m, p).cramer_rao_sd, 0.8 * find(d, p).cramer_rao_sd);
  }
}

TEST(OutputError, HeavyDampingLeavesCmAlphaPoorlyIdentified) {
  // Thesis G.1: Cm_alpha = 0.0005 +/- 0.002 per deg, "not well identified
  // because of the very high damping". The bound must exceed the value,
  // while the control derivative Cm_delta_e is known to a few percent.
  const airframe::Aircraft ac = uav();
  const OutputErrorResult r =
      estimate_output_error(perturbed(ac), fly_identification_input(ac, noisy_flight(InputShape::doublet, 5)));
  EXPECT_GT(find(r, Parameter::Cm_alpha).cramer_rao_sd, std::abs(ac.stability_derivatives->Cm_alpha));
  EXPECT_LT(find(r, Parameter::Cm_delta_e).cramer_rao_sd, 0.05 * std::abs(ac.stability_derivatives->Cm_delta_e));
  // A correlation of Cm_alpha with some other parameter shows why.
  const auto n = r.correlation.rows();
  double worst = 0.0;
  for (Eigen::Index j = 0; j < n; ++j)
    if (r.estimated[static_cast<std::size_t>(j)] != Parameter::Cm_alpha)
      worst = std::max(worst, std::abs(r.correlation(2, j)));
  EXPECT_GT(worst, 0.5);
  EXPECT_NEAR(r.correlation(2, 2), 1.0, 1e-12);
}

std::string csv_of(const FlightData& d) {
  std::ostringstream s;
  s.precision(12);
  s << "# a comment line\nt_s,elevator_deg,alpha_deg,q_deg_s,theta_deg,ignored\n";
  for (std::size_t k = 0; k < d.t_s.size(); ++k)
    s << d.t_s[k] << "," << d.elevator_rad[k] / kDeg << "," << d.alpha_rad[k] / kDeg << "," << d.q_rad_s[k] / kDeg << ","
      << d.theta_rad[k] / kDeg << ",7\n";
  return s.str();
}

std::string field_of_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_flight_data_csv(in, "test.csv");
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

TEST(FlightDataCsv, ReadsTheColumnsReckonWritesInDegrees) {
  SimulatedFlight f;
  f.input = {InputShape::doublet, 2.0 * kDeg, 0.3, 1.0};
  const FlightData d = fly_identification_input(uav(), f);
  std::istringstream in(csv_of(d));
  const FlightData back = read_flight_data_csv(in, "test.csv");
  ASSERT_EQ(back.t_s.size(), d.t_s.size());
  EXPECT_TRUE(back.has_theta());
  EXPECT_NEAR(back.q_rad_s[70], d.q_rad_s[70], 1e-12);
  EXPECT_NEAR(back.elevator_rad[60], 2.0 * kDeg, 1e-12);
}

TEST(FlightDataCsv, BadDataNamesTheColumn) {
  SimulatedFlight f;
  f.input = {InputShape::doublet, 2.0 * kDeg, 0.3, 1.0};
  const std::string good = csv_of(fly_identification_input(uav(), f));
  // A column missing.
  std::string no_q = good;
  no_q.replace(no_q.find("q_deg_s"), 7, "r_deg_s");
  EXPECT_EQ(field_of_error(no_q), "q_deg_s");
  // NaN in a cell.
  std::string nan = good;
  const auto line = nan.find('\n', nan.find("t_s")) + 1;
  const auto third = nan.find(',', nan.find(',', line) + 1) + 1;  // alpha_deg of the first row
  nan.replace(third, nan.find(',', third) - third, "nan");
  EXPECT_EQ(field_of_error(nan), "alpha_deg");
  // Too short: the header and 10 rows.
  std::string shortened;
  std::istringstream in(good);
  std::string l;
  for (int i = 0; i < 12 && std::getline(in, l); ++i) shortened += l + "\n";
  EXPECT_EQ(field_of_error(shortened), "t_s");
  // No excitation: the elevator never moves.
  SimulatedFlight still = f;
  still.input.start_s = 100.0;  // after the end
  EXPECT_EQ(field_of_error(csv_of(fly_identification_input(uav(), still))), "elevator_deg");
}

TEST(OutputError, NeedsStabilityDerivativesAndKnownParameterNames) {
  SimulatedFlight f;
  f.input = {InputShape::doublet, 2.0 * kDeg, 0.3, 1.0};
  const FlightData d = fly_identification_input(uav(), f);
  airframe::Aircraft dimensional = uav();  // as if given by dimensional derivatives
  dimensional.stability_derivatives.reset();
  EXPECT_THROW(estimate_output_error(dimensional, d), InputError);
  EXPECT_THROW(parse_parameter_list("CL_alpha,Cm_qq"), InputError);
  EXPECT_EQ(parse_parameter_list("Cm_q,Cm_delta_e").size(), 2u);
  EXPECT_EQ(parse_parameter_list("default,input_delay", "estimate", false).size(), 8u);
  OutputErrorOptions twice;
  twice.estimate = {Parameter::Cm_q, Parameter::Cm_q};
  EXPECT_THROW(estimate_output_error(uav(), d, twice), InputError);
}

}  // namespace
}  // namespace reckon::identify
