// Run-time horizon changes (issue 7 item 8) and the stale-frame hold
// (issue 7 item 7) of the discrete predictors.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "compensate/horizon_gains.h"
#include "compensate/kalman_predictor.h"
#include "compensate/spec.h"
#include "lti/discretise.h"

namespace rc = reckon::compensate;
namespace lti = reckon::lti;

namespace {
const reckon::airframe::Aircraft& uav() {
  static const reckon::airframe::Aircraft ac = reckon::airframe::load_catalogue_aircraft("utility-uav");
  return ac;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

void expect_gains(const lti::Matrix& K_phi, double K_gamma, const lti::Matrix& want_phi, double want_gamma, double tol) {
  ASSERT_EQ(K_phi.cols(), want_phi.cols());
  for (Eigen::Index j = 0; j < K_phi.cols(); ++j) EXPECT_LE(rel(K_phi(0, j), want_phi(0, j)), tol) << "K phi(" << j << ")";
  EXPECT_LE(rel(K_gamma, want_gamma), tol) << "K Gamma";
}

const double kHorizons[] = {0.0, 0.0031, 0.1, 0.2537, 0.4, 0.61803, 1.0};
}  // namespace

TEST(HorizonGains, OneStateClosedForm) {
  // x' = -a x + b u: K phi = e^{-a tau}, K Gamma = b (1 - e^{-a tau}) / a (eq. 4.11-4.12).
  const double a = 2.0, b = 3.0;
  const rc::HorizonGains g(lti::Matrix::Constant(1, 1, -a), lti::Matrix::Constant(1, 1, b), lti::Matrix::Ones(1, 1), 2.0);
  lti::Matrix kphi(1, 1);
  for (double tau : {0.0, 0.0031, 0.2537, 0.4, 1.999, 2.0}) {
    const double kg = g.evaluate(tau, kphi);
    EXPECT_NEAR(kphi(0, 0), std::exp(-a * tau), 1e-14) << tau;
    EXPECT_NEAR(kg, b * (1 - std::exp(-a * tau)) / a, 1e-14) << tau;
  }
  EXPECT_THROW(g.evaluate(2.01, kphi), reckon::InputError);
  EXPECT_THROW(g.evaluate(-0.001, kphi), reckon::InputError);
}

TEST(HorizonChange, StatePredictorEqualsOneBuiltForThatDelay) {
  const lti::StateSpace m = uav().pilot_model();
  rc::StatePredictorOptions o;
  o.delay_s = 0.1;
  rc::DiscreteStatePredictor d(rc::StatePredictor(m, o), 1.0 / 30);
  d.allow_horizon_changes(1.0);
  for (double tau : kHorizons) {
    d.set_horizon_s(tau);
    rc::StatePredictorOptions ot = o;
    ot.delay_s = tau;
    const rc::StatePredictor want(m, ot);
    expect_gains(d.K_phi(), d.K_gamma(), want.K_phi(), want.K_gamma(), 1e-12);
  }
}

TEST(HorizonChange, KalmanPredictorEqualsOneBuiltForThatDelay) {
  // The Section 5.5 Kalman predictor (turbulence states): gains and the
  // frames the observer's stick is delayed by, then whole step sequences.
  rc::KalmanPredictorOptions o;
  o.variant = rc::KalmanVariant::alpha_q_theta_kalman;
  o.delay_s = 0.1;
  const double dt = 1.0 / 30;
  const auto built_at = [&](double tau) {
    rc::KalmanPredictorOptions ot = o;
    ot.delay_s = tau;
    return std::get<rc::ObserverPredictor>(rc::make_section55_predictor(uav(), ot));
  };
  rc::DiscreteObserverPredictor d(built_at(0.1), dt);
  d.allow_horizon_changes(1.0);
  for (double tau : kHorizons) {
    d.set_horizon_s(tau);
    const rc::ObserverPredictor want = built_at(tau);
    expect_gains(d.K_phi(), d.K_gamma(), want.predictor().K_phi(), want.predictor().K_gamma(), 1e-12);
    rc::DiscreteObserverPredictor w(want, dt);
    EXPECT_EQ(d.delay_frames(), w.delay_frames()) << tau;
    d.reset();
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
      lti::Vector y(3);
      y << 0.01 * std::sin(0.1 * k), 0.02 * std::cos(0.07 * k), 0.03 * std::sin(0.05 * k);
      const double u = std::sin(0.13 * k);
      worst = std::max(worst, std::abs(d.step(y, u) - w.step(y, u)));
    }
    EXPECT_LT(worst, 1e-12) << "tau " << tau;
  }
}

TEST(HorizonChange, RefusedWhereTheHorizonIsFixedOrUnprepared) {
  rc::SpecContext ctx;
  ctx.plant = uav().pilot_model();
  ctx.aircraft = uav();
  for (const char* spec : {"leadlag:method=crane,wc=3.5,delay=0.2", "velocity:delay=0.2", "none"}) {
    auto c = rc::parse_compensator_spec(spec, ctx)->discretise(1.0 / 30, 0.2);
    EXPECT_FALSE(c->horizon_adjustable()) << spec;
    try {
      c->allow_horizon_changes(1.0);
      ADD_FAILURE() << spec << " accepted a horizon change";
    } catch (const reckon::InputError& e) {
      EXPECT_EQ(e.field(), "horizon") << spec;
    }
  }
  auto k = rc::parse_compensator_spec("kalman:measure=theta+washout:tau=1", ctx)->discretise(1.0 / 30, 0.2);
  EXPECT_TRUE(k->horizon_adjustable());
  try {
    k->set_horizon_s(0.3);
    ADD_FAILURE() << "set_horizon_s before allow_horizon_changes";
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "horizon_s");
  }
  k->allow_horizon_changes(0.5);
  k->set_horizon_s(0.5);
  try {
    k->set_horizon_s(0.6);
    ADD_FAILURE() << "horizon past the prepared range";
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "horizon_s");
    EXPECT_EQ(e.value(), "0.6");
  }
}

TEST(StaleFrame, FullStatePredictorHoldsItsLastGoodState) {
  // A frame without fresh telemetry: the state part K phi x of eq. 4.13
  // stays at the last good x, the stick part K Gamma u still follows the
  // pilot's stick.
  rc::SpecContext ctx;
  ctx.plant = uav().pilot_model();
  ctx.aircraft = uav();
  auto c = rc::parse_compensator_spec("predictor:delay=0.2", ctx)->discretise(1.0 / 30, 0.2);
  rc::StatePredictorOptions o;
  o.delay_s = 0.2;
  const rc::StatePredictor p(ctx.plant, o);
  const rc::StationFrame good{0.3, 0.02, -0.05, 0.1, true};
  const double out = c->step(good).theta_shown_rad;
  const lti::Matrix Kphi = p.K_phi();
  const double want = Kphi(0, 0) * good.alpha_delayed_rad + Kphi(0, 1) * good.q_delayed_rad_s +
                      Kphi(0, 2) * good.theta_delayed_rad + p.K_gamma() * good.stick;
  EXPECT_NEAR(out, want, 1e-15);
  const rc::StationFrame stale{-0.4, 9.0, 9.0, 9.0, false};  // garbage states, a new stick
  EXPECT_NEAR(c->step(stale).theta_shown_rad, want + p.K_gamma() * (stale.stick - good.stick), 1e-15);
}

TEST(StaleFrame, KalmanPredictorMakesTheTimeUpdateOnly) {
  // xhat+ = Ad xhat + Bd u(k - N): the model's ZOH, recomputed here; the
  // stale y must not enter.
  rc::KalmanPredictorOptions o;
  o.variant = rc::KalmanVariant::alpha_q_theta_kalman;
  o.delay_s = 0.1;
  const auto pred = std::get<rc::ObserverPredictor>(rc::make_section55_predictor(uav(), o));
  const double dt = 1.0 / 30;
  rc::DiscreteObserverPredictor d(pred, dt);
  const int N = d.delay_frames();
  std::vector<double> sticks;
  for (int k = 0; k < 40; ++k) {
    lti::Vector y(3);
    y << 0.01 * k, 0.002, -0.003 * k;
    sticks.push_back(0.1 * std::sin(0.3 * k));
    d.step(y, sticks.back());
  }
  const auto n = pred.model().n_states();
  const lti::DiscreteStateSpace z = lti::c2d_zoh(
      lti::StateSpace(pred.model().A(), pred.model().B(), lti::Matrix::Identity(n, n), lti::Matrix::Zero(n, 1)), dt);
  const lti::Vector x0 = d.estimate();
  const double u = 0.25;
  sticks.push_back(u);
  const double u_delayed = sticks[sticks.size() - 1 - static_cast<std::size_t>(N)];
  lti::Vector garbage(3);
  garbage << 5, 5, 5;
  const double out = d.step(garbage, u, false);
  const lti::Vector want = z.Ad * x0 + z.Bd.col(0) * u_delayed;
  EXPECT_LT((d.estimate() - want).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(out, (pred.predictor().K_phi() * x0)(0, 0) + pred.predictor().K_gamma() * u, 1e-15);
}
