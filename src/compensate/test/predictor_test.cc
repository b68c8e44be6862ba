// State predictors (eq. 3.7-3.13, 4.10-4.13), the deadband model and the
// McFarland velocity predictor.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "compensate/observer_predictor.h"
#include "compensate/state_predictor.h"
#include "compensate/velocity_predictor.h"
#include "lti/discretise.h"
#include "lti/frequency_response.h"

namespace rc = reckon::compensate;
namespace lti = reckon::lti;
using cd = std::complex<double>;

namespace {
lti::StateSpace uav() { return reckon::airframe::load_catalogue_aircraft("utility-uav").pilot_model(); }

cd closed_form_predictor(const lti::StateSpace& p, const rc::StatePredictor& sp, double w, double delay) {
  // K phi (jwI - A)^{-1} B e^{-jw delay} + K Gamma, evaluated directly.
  const auto n = p.n_states();
  const Eigen::MatrixXcd M = cd(0, w) * Eigen::MatrixXcd::Identity(n, n) - p.A().cast<cd>();
  const cd g = (sp.K_phi().cast<cd>() * M.partialPivLu().solve(p.B().cast<cd>()))(0, 0);
  return g * std::exp(cd(0, -w * delay)) + sp.K_gamma();
}
}  // namespace

TEST(StatePredictor, OneStateClosedForm) {
  // x' = -a x + b u: phi = e^{-a tau}, Gamma = b (1 - e^{-a tau}) / a.
  const double a = 2.0, b = 3.0, tau = 0.3;
  lti::StateSpace s(lti::Matrix::Constant(1, 1, -a), lti::Matrix::Constant(1, 1, b), lti::Matrix::Ones(1, 1), lti::Matrix::Zero(1, 1));
  s.states = {{"theta", "rad"}};
  rc::StatePredictorOptions o;
  o.delay_s = tau;
  const rc::StatePredictor p(s, o);
  EXPECT_NEAR(p.phi()(0, 0), std::exp(-a * tau), 1e-14);
  EXPECT_NEAR(p.gamma()(0, 0), b * (1 - std::exp(-a * tau)) / a, 1e-14);
}

TEST(StatePredictor, SingularAIsFine) {
  // theta' = q: A has a zero eigenvalue (eq. 4.11's A^{-1} does not exist).
  const lti::StateSpace m = uav();
  rc::StatePredictorOptions o;
  o.delay_s = 0.2;
  const rc::StatePredictor p(m, o);
  EXPECT_TRUE(p.phi().allFinite());
  EXPECT_TRUE(p.gamma().allFinite());
}

TEST(StatePredictor, ConstantInputRestoresTheDelayFreeOutputExactly) {
  // Simulate the UAV exactly (ZOH, piecewise-constant stick), delay its
  // states by N frames, predict N dt ahead: once the stick has been
  // constant for the delay, the prediction is the undelayed pitch.
  const lti::StateSpace m = uav();
  const double dt = 1.0 / 30, tau = 6 * dt;
  const auto d = lti::c2d_zoh(m, dt);
  rc::StatePredictorOptions o;
  o.delay_s = tau;
  rc::DiscreteStatePredictor p(rc::StatePredictor(m, o), dt);
  std::deque<lti::Vector> line;
  lti::Vector x = lti::Vector::Zero(m.n_states());
  double worst_after = 0, worst_before = 0;
  for (int k = 0; k < 200; ++k) {
    const double stick = k < 60 ? 0.1 : -0.05;  // two constant segments
    line.push_back(x);
    const lti::Vector xd = line.size() > 6 ? line[line.size() - 7] : lti::Vector::Zero(m.n_states());
    if (line.size() > 7) line.pop_front();
    const double theta_pred = p.step(xd, stick);
    const double theta_true = (m.C() * x)(0, 0);
    // x(k) is the response to stick up to k-1; the prediction of x(k) from
    // x(k-6) needs the stick over k-6..k-1 = the current one when constant.
    const bool settled = (k >= 6 && k < 60) || k >= 66;
    (settled ? worst_after : worst_before) = std::max(settled ? worst_after : worst_before, std::abs(theta_pred - theta_true));
    x = d.Ad * x + d.Bd * stick;
  }
  EXPECT_LT(worst_after, 1e-12);
  EXPECT_GT(worst_before, 1e-4);  // the transient right after a change is not predicted
}

TEST(StatePredictor, LinearFaceIsEq39WithTheDelayedAndUndelayedPaths) {
  const lti::StateSpace m = uav();
  rc::StatePredictorOptions o;
  o.delay_s = 0.2;
  const rc::StatePredictor p(m, o);
  const lti::DelayedSystem v = p.pilot_view(m, 0.2);
  for (double w : {0.1, 1.0, 3.0, 10.0}) {
    const cd expect = closed_form_predictor(m, p, w, m.delay_s() + 0.2);
    EXPECT_NEAR(std::abs(v.response(w) - expect), 0.0, 1e-12 * std::abs(expect)) << w;
  }
  // Low frequency: the compensated loop matches the uncompensated plant
  // without the additional delay (the predictor is exact for constant input).
  for (double w : {0.05, 0.2}) {
    const cd g0 = lti::freq_response(m, w);
    EXPECT_LT(std::abs(v.response(w) - g0) / std::abs(g0), 5e-3) << w;
  }
}

TEST(StatePredictor, IntegratedPitchRateCarriesTheTransientOffset) {
  // Integrating the predicted q (Section 4.2) differs from predicting theta
  // by [C_theta phi B (1 - e^{-sT}) - C_theta Gamma s] / s (T the delay on
  // the telemetered states): a permanent offset C_theta (tau phi B - Gamma) u
  // after every stick change, the drift the washout was added for.
  const lti::StateSpace m = uav();
  rc::StatePredictorOptions o;
  o.delay_s = 0.2;
  const rc::StatePredictor th(m, o);
  o.predict = rc::PredictedState::q;
  const rc::StatePredictor q(m, o);
  EXPECT_TRUE(q.integrates());
  const double T = m.delay_s() + 0.2;
  const lti::Matrix ct = rc::state_row(m, "theta", "t");
  const double cphib = (ct * th.phi() * m.B())(0, 0), cgam = (ct * th.gamma())(0, 0);
  EXPECT_GT(std::abs(0.2 * cphib - cgam), 1e-3);
  for (double w : {0.1, 1.0, 5.0}) {
    const cd s(0, w);
    const cd expect = (cphib * (1.0 - std::exp(-s * T)) - cgam * s) / s;
    const cd got = q.pilot_view(m, 0.2).response(w) - th.pilot_view(m, 0.2).response(w);
    EXPECT_LT(std::abs(got - expect), 1e-9 * std::abs(expect)) << w;
  }
  // With nothing to predict both are the plant.
  const rc::StatePredictor t0(m, rc::StatePredictorOptions{});
  for (double w : {0.5, 2.0}) EXPECT_NEAR(std::abs(t0.pilot_view(m, 0.0).response(w) - lti::freq_response(m, w)), 0.0, 1e-12);
}

TEST(StatePredictor, UnknownStateAndBadDelayAreInputErrors) {
  const lti::StateSpace m = uav();
  try {
    rc::parse_predicted_state("predict", "beta");
    FAIL();
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "predict");
    EXPECT_EQ(e.value(), "beta");
  }
  // predict=q on a model without a state named q names the state.
  const lti::StateSpace unnamed(m.A(), m.B(), m.C(), m.D(), m.delay_s());
  rc::StatePredictorOptions o;
  o.predict = rc::PredictedState::q;
  try {
    rc::StatePredictor p(unnamed, o);
    FAIL();
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "predict");
    EXPECT_EQ(e.value(), "q");
  }
  o.predict = rc::PredictedState::theta;
  o.delay_s = -0.1;
  EXPECT_THROW(rc::StatePredictor(m, o), reckon::InputError);
}

TEST(InputModel, DeadZoneAndLimit) {
  rc::InputModel im;
  im.deadband = 0.1;
  im.limit = 1.0;
  EXPECT_DOUBLE_EQ(im.apply(0.05), 0.0);
  EXPECT_DOUBLE_EQ(im.apply(-0.1), 0.0);
  EXPECT_DOUBLE_EQ(im.apply(0.3), 0.2);
  EXPECT_DOUBLE_EQ(im.apply(-0.3), -0.2);
  EXPECT_DOUBLE_EQ(im.apply(5.0), 0.9);
  const auto ac = reckon::airframe::load_catalogue_aircraft("utility-uav");
  const rc::InputModel u = rc::input_model_from_aircraft(ac, true, true);
  EXPECT_NEAR(u.deadband, 0.25 / 20.0, 1e-12);  // 0.25 deg over K_G = 20 deg/unit
  EXPECT_NEAR(u.limit, 1.0, 1e-12);
}

TEST(StatePredictor, DeadbandInTheModelRemovesThePredictionOffset) {
  // The aircraft responds through a 0.25 deg dead zone (Section 4.2.1). A
  // predictor that models it predicts exactly again for constant stick;
  // one that does not carries an offset.
  const auto ac = reckon::airframe::load_catalogue_aircraft("utility-uav");
  const lti::StateSpace m = ac.pilot_model();
  const rc::InputModel dz = rc::input_model_from_aircraft(ac, true, false);
  const double dt = 1.0 / 30;
  const auto d = lti::c2d_zoh(m, dt);
  rc::StatePredictorOptions o;
  o.delay_s = 3 * dt;
  rc::DiscreteStatePredictor linear(rc::StatePredictor(m, o), dt);
  o.input = dz;
  rc::DiscreteStatePredictor modelled(rc::StatePredictor(m, o), dt);
  std::deque<lti::Vector> line;
  lti::Vector x = lti::Vector::Zero(m.n_states());
  double err_lin = 0, err_dz = 0;
  const double stick = 0.03;  // 0.6 deg of elevator, 0.35 deg beyond the dead zone
  for (int k = 0; k < 60; ++k) {
    line.push_back(x);
    const lti::Vector xd = line.size() > 3 ? line[line.size() - 4] : lti::Vector::Zero(m.n_states());
    if (line.size() > 4) line.pop_front();
    const double a = linear.step(xd, stick), b = modelled.step(xd, stick);
    if (k >= 3) {
      const double truth = (m.C() * x)(0, 0);
      err_lin = std::max(err_lin, std::abs(a - truth));
      err_dz = std::max(err_dz, std::abs(b - truth));
    }
    x = d.Ad * x + d.Bd * dz.apply(stick);
  }
  EXPECT_LT(err_dz, 1e-12);
  EXPECT_GT(err_lin, 1e-4);
}

TEST(Luenberger, PlacesTheRequestedPoles) {
  const lti::StateSpace m = uav();
  const lti::Matrix c = rc::state_row(m, "theta", "t");
  Eigen::VectorXcd poles(3);
  poles << cd(-8, 6), cd(-8, -6), cd(-5, 0);
  const lti::Matrix L = rc::luenberger_gain(m.A(), c, poles);
  Eigen::VectorXcd e = (m.A() - L * c).eigenvalues();
  std::sort(e.data(), e.data() + e.size(), [](cd a, cd b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  EXPECT_NEAR(std::abs(e(0) - cd(-8, -6)), 0, 1e-8);
  EXPECT_NEAR(std::abs(e(1) - cd(-8, 6)), 0, 1e-8);
  EXPECT_NEAR(std::abs(e(2) - cd(-5, 0)), 0, 1e-8);
}

TEST(ObserverPredictor, MatchedModelGivesTheFullStateLinearFace) {
  // Eq. 3.12-3.13: with the model equal to the plant the observer error is
  // not excited by u, so the output-feedback predictor's transfer equals the
  // full-state one ("negligible effect on frequency domain analysis").
  const lti::StateSpace m = uav();
  const lti::Matrix c = rc::state_row(m, "theta", "t");
  const lti::Matrix L = rc::luenberger_gain(m.A(), c, rc::default_observer_poles(m.A(), 4.0));
  rc::ObserverPredictorOptions o;
  o.delay_s = 0.2;
  o.measured = {rc::StationState::theta};
  const rc::ObserverPredictor op(m, L, o);
  rc::StatePredictorOptions so;
  so.delay_s = 0.2;
  const rc::StatePredictor sp(m, so);
  for (double w : {0.2, 1.0, 4.0, 15.0}) {
    const cd a = op.pilot_view(m, 0.2).response(w), b = sp.pilot_view(m, 0.2).response(w);
    EXPECT_LT(std::abs(a - b), 1e-9 * std::abs(b)) << w;
  }
  // A mismatched delay (actual 0.3, compensated 0.2) makes them differ.
  EXPECT_GT(std::abs(op.pilot_view(m, 0.3).response(3.0) - sp.pilot_view(m, 0.3).response(3.0)), 1e-4);
}

TEST(ObserverPredictor, DiscreteObserverConvergesAndPredicts) {
  // Telemetered theta only; observer starts wrong (zero) while the aircraft
  // is already disturbed; after convergence the prediction is exact for a
  // constant stick.
  const lti::StateSpace m = uav();
  const double dt = 1.0 / 30, tau = 5 * dt;
  const lti::Matrix c = rc::state_row(m, "theta", "t");
  const lti::Matrix L = rc::luenberger_gain(m.A(), c, rc::default_observer_poles(m.A(), 4.0));
  rc::ObserverPredictorOptions o;
  o.delay_s = tau;
  o.measured = {rc::StationState::theta};
  const rc::ObserverPredictor op(m, L, o);
  rc::DiscreteObserverPredictor dp(op, dt);
  EXPECT_EQ(dp.delay_frames(), 5 + static_cast<int>(std::llround(m.delay_s() / dt)));
  // Drive it the way the station would: y is theta measured D + tau late.
  const int lag = dp.delay_frames();
  const auto d = lti::c2d_zoh(m, dt);
  std::deque<double> ys;
  lti::Vector x = lti::Vector::Zero(m.n_states());
  x(0) = 0.02;  // an initial disturbance the observer does not know
  double last_err = 1;
  for (int k = 0; k < 600; ++k) {
    const double stick = 0.05;
    ys.push_back((m.C() * x)(0, 0));
    const double y = ys.size() > static_cast<std::size_t>(lag) ? ys[ys.size() - 1 - lag] : 0.0;
    const double pred = dp.step((lti::Vector(1) << y).finished(), stick);
    // The prediction refers to the pitch D earlier than now (the baseline
    // delay is not compensated): compare with theta D ago.
    const int back = lag - 5;
    if (ys.size() > static_cast<std::size_t>(back)) last_err = std::abs(pred - ys[ys.size() - 1 - back]);
    x = d.Ad * x + d.Bd * stick;
  }
  EXPECT_LT(last_err, 1e-9);
  Eigen::VectorXcd ev = dp.error_dynamics().eigenvalues();
  for (auto e : ev) EXPECT_LT(std::abs(e), 1.0);
}

TEST(VelocityPredictor, MatchesThePureLeadAtTheTuningFrequencyAndRamps) {
  rc::VelocityPredictorOptions o;
  o.delay_s = 0.2;
  o.rate_hz = 30;
  o.tuning_hz = 2.5;
  const rc::VelocityPredictor v(o);
  const double wt = 2 * std::numbers::pi * 2.5;
  const cd p = v.response(wt);
  EXPECT_NEAR(std::abs(p - std::exp(cd(0, wt * 0.2))), 0.0, 1e-12);
  EXPECT_NEAR(v.b()[0] + v.b()[1] + v.b()[2], 0.2, 1e-14);
  // Discrete: a ramp U = t, V = 1 is predicted exactly 0.2 s ahead.
  rc::DiscreteVelocityPredictor d(v);
  d.reset(1.0);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(d.step(k / 30.0, 1.0), k / 30.0 + 0.2, 1e-14);
  // Linear face on a plant: response equals plant * P(jw) with delay.
  lti::StateSpace s(lti::Matrix::Constant(1, 1, -1.0), lti::Matrix::Ones(1, 1), lti::Matrix::Ones(1, 1), lti::Matrix::Zero(1, 1));
  const lti::DelayedSystem view = v.pilot_view(s, 0.2);
  for (double w : {0.5, 3.0, wt}) {
    const cd g = 1.0 / cd(1, w) * std::exp(cd(0, -0.2 * w));
    EXPECT_NEAR(std::abs(view.response(w) - g * v.response(w)), 0.0, 1e-12) << w;
  }
  EXPECT_NEAR(std::abs(view.response(wt) - 1.0 / cd(1, wt)), 0.0, 1e-12);  // the delay is gone at w_t
  o.tuning_hz = 15;
  EXPECT_THROW(rc::VelocityPredictor{o}, reckon::InputError);  // at Nyquist
}

TEST(StatePredictor, ModelWithoutNamedStatesPredictsItsOutput) {
  // A state-space JSON need not name its states; predict=theta then predicts
  // the output, z = C phi x + C Phi B u (eq. 3.8 as printed). For the UAV,
  // whose output is the theta state, that is the same predictor.
  const lti::StateSpace named = uav();
  lti::StateSpace unnamed(named.A(), named.B(), named.C(), named.D(), named.delay_s());
  ASSERT_NE(unnamed.states[2].name, "theta");
  rc::StatePredictorOptions o;
  o.delay_s = 0.2;
  const rc::StatePredictor a(named, o), b(unnamed, o);
  EXPECT_NEAR((a.K_phi() - b.K_phi()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(a.K_gamma(), b.K_gamma(), 1e-14);
  EXPECT_NEAR(std::abs(a.pilot_view(named, 0.2).response(2.0) - b.pilot_view(unnamed, 0.2).response(2.0)), 0.0, 1e-12);
  // A feedthrough would need a D u(t) term the predictor does not have.
  lti::StateSpace with_d(named.A(), named.B(), named.C(), lti::Matrix::Constant(1, 1, 0.5));
  EXPECT_THROW(rc::StatePredictor(with_d, o), reckon::InputError);
  // predict=q still needs a state named q.
  o.predict = rc::PredictedState::q;
  EXPECT_THROW(rc::StatePredictor(unnamed, o), reckon::InputError);
}
