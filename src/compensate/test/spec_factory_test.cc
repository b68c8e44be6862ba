// The typed compensator spec and its factory (compensator_spec.h,
// factory.h), the tf:/ss: blocks in series (series_block.h), the display
// output of a step and the reset at a trimmed frame (compensator.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "compensate/spec.h"
#include "lti/frequency_response.h"

namespace rc = reckon::compensate;
namespace lti = reckon::lti;
using cd = std::complex<double>;

namespace {
const reckon::airframe::Aircraft& uav() {
  static const reckon::airframe::Aircraft ac = reckon::airframe::load_catalogue_aircraft("utility-uav");
  return ac;
}
rc::SpecContext uav_context() { return {uav().pilot_model(), uav(), {}}; }

template <class F>
void expect_field(F&& f, const std::string& field, const std::string& value, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << what << " was accepted";
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), field) << what << ": " << e.what();
    EXPECT_EQ(e.value(), value) << what << ": " << e.what();
  }
}
}  // namespace

TEST(TypedSpec, TheGrammarOnlyProducesTheSpecTheFactoryBuilds) {
  const rc::CompensatorSpec s = rc::parse_spec("predictor:delay=0.2,predict=q+washout:tau=2");
  const auto* p = std::get_if<rc::PredictorSpec>(&s);
  ASSERT_NE(p, nullptr);
  ASSERT_TRUE(p->delay_s && p->washout_tau_s);
  EXPECT_DOUBLE_EQ(*p->delay_s, 0.2);
  EXPECT_DOUBLE_EQ(*p->washout_tau_s, 2.0);
  EXPECT_EQ(p->predict, rc::PredictedState::q);
  // Built from the struct, the same canonical text as from the text.
  rc::PredictorSpec typed;
  typed.delay_s = 0.2;
  typed.predict = rc::PredictedState::q;
  typed.washout_tau_s = 2.0;
  const auto ctx = uav_context();
  EXPECT_EQ(rc::make_compensator(typed, ctx)->spec(), "predictor:delay=0.2,deadband=off,limits=off,predict=q+washout:tau=2");
  EXPECT_EQ(rc::parse_compensator_spec("predictor:delay=0.2,predict=q,washout=2", ctx)->spec(), rc::to_text(typed));
  // Observer and Kalman measured-state sets are enums.
  const auto o = std::get<rc::ObserverSpec>(rc::parse_spec("observer:measure=q"));
  ASSERT_EQ(o.measure.size(), 1u);
  EXPECT_EQ(o.measure[0], rc::StationState::q);
  EXPECT_EQ(std::get<rc::KalmanSpec>(rc::parse_spec("kalman:measure=alpha-q")).measure, rc::KalmanVariant::alpha_q);
  EXPECT_EQ(rc::parse_lead_lag_method("m", "fp"), rc::LeadLagMethod::franklin_powell);
  expect_field([] { rc::parse_lead_lag_method("--method", "lag"); }, "--method", "lag", "method lag");
}

TEST(TypedSpec, ValidateNamesTheFieldInTheCompensatorKeyScheme) {
  rc::LeadLagSpec ll;
  ll.wc_rad_s = -1;
  expect_field([&] { ll.validate(); }, "compensator.wc", "-1", "wc -1");
  rc::VelocitySpec v;
  v.rate_hz = 0;
  expect_field([&] { v.validate(); }, "compensator.rate", "0", "rate 0");
  rc::PredictorSpec p;
  p.delay_s = -0.5;
  expect_field([&] { p.validate(); }, "compensator.delay", "-0.5", "delay -0.5");
  p.delay_s = 0.1;
  p.washout_tau_s = 0.0;
  expect_field([&] { rc::make_compensator(p, uav_context()); }, "compensator.washout", "0", "washout 0");
  rc::ObserverSpec o;
  o.measure = {rc::StationState::alpha, rc::StationState::theta};
  expect_field([&] { o.validate(); }, "compensator.measure", "2 states", "two measured states");
  rc::KalmanSpec k;
  k.q = 0;
  expect_field([&] { k.validate(); }, "compensator.q", "0", "q 0");
  k.q = 0.01;
  k.r_deg2[2] = 0;  // theta, measured by the default variant
  expect_field([&] { k.validate(); }, "compensator.r", "0", "r_theta 0");
  rc::TransferFunctionSpec tf{{1, 0, 0}, {1, 1}};
  expect_field([&] { tf.validate(); }, "compensator.num", "1,0,0", "improper tf");
  tf = {{1}, {0, 0}};
  expect_field([&] { tf.validate(); }, "compensator.den", "0,0", "zero den");
  expect_field([] { rc::parse_spec("tf:num=1"); }, "compensator", "tf:num=1", "tf without den");
  expect_field([] { rc::parse_spec("tf:num=1;den=x"); }, "compensator.den", "'x'", "tf bad number");
  expect_field([] { rc::parse_spec("observer:measure=gamma"); }, "compensator.measure", "gamma", "unknown station state");
  expect_field([] { rc::parse_spec("ss:"); }, "compensator.file", "\"\"", "ss without a file");
}

TEST(SeriesBlock, TfViewIsTheBlockInFrontOfTheDelayedPlant) {
  // tf:num=0.5,1;den=0.1,1 = (0.5 s + 1)/(0.1 s + 1): the pilot sees
  // plant(jw) e^{-jw d} (0.5 jw + 1)/(0.1 jw + 1).
  const auto ctx = uav_context();
  const auto c = rc::parse_compensator_spec("tf:num=0.5,1;den=0.1,1", ctx);
  EXPECT_EQ(c->spec(), "tf:num=0.5,1;den=0.1,1");
  EXPECT_EQ(c->compensated_delay_s(0.2), 0.0);
  for (double w : {0.3, 2.0, 9.0}) {
    const cd block = cd(1, 0.5 * w) / cd(1, 0.1 * w);
    const cd want = lti::freq_response(ctx.plant, w, 0.2) * block;
    EXPECT_LT(std::abs(c->pilot_view(ctx.plant, 0.2).response(w) - want), 1e-12 * std::abs(want)) << w;
  }
}

TEST(SeriesBlock, UnityBlockIsExactlyTheUncompensatedLoop) {
  const auto ctx = uav_context();
  const auto unity = rc::parse_compensator_spec("tf:num=1;den=1", ctx);
  for (double w : {0.5, 3.0}) EXPECT_EQ(unity->pilot_view(ctx.plant, 0.1).response(w), lti::DelayedSystem(ctx.plant, 0.1).response(w));
  auto d = unity->discretise(1.0 / 30, 0.1);
  d->reset();
  rc::StationFrame f;
  for (int k = 0; k < 50; ++k) {
    f.theta_delayed_rad = 0.01 * std::sin(0.3 * k) - 0.002 * k;
    f.stick = 0.3;
    const rc::DisplayOutput o = d->step(f);
    EXPECT_EQ(o.theta_shown_rad, f.theta_delayed_rad) << k;
    EXPECT_EQ(o.theta_pred_rad, f.theta_delayed_rad) << k;
    EXPECT_EQ(o.horizon_s, 0.0);
  }
}

TEST(SeriesBlock, DiscreteFaceIsTheZohOfTheBlockOnTheDisplayedPitch) {
  // 1/(0.5 s + 1) on a unit step of theta_D: the ZOH samples of the step
  // response, 1 - e^{-k dt / 0.5}; reset at a frame starts at its steady state.
  const auto ctx = uav_context();
  const double dt = 1.0 / 30;
  auto d = rc::parse_compensator_spec("tf:num=1;den=0.5,1", ctx)->discretise(dt, 0.0);
  d->reset();
  rc::StationFrame f;
  f.theta_delayed_rad = 1.0;
  for (int k = 0; k < 60; ++k) EXPECT_NEAR(d->step(f).theta_shown_rad, 1.0 - std::exp(-k * dt / 0.5), 1e-12) << k;
  f.theta_delayed_rad = 0.04;
  d->reset(f);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(d->step(f).theta_shown_rad, 0.04, 1e-15) << k;
}

TEST(SeriesBlock, SsFileEqualsTheSameTf) {
  // ss:FILE with the controllable realisation of (0.5 s + 1)/(0.1 s + 1) =
  // 5 - 40/(s + 10): A = -10, B = 1, C = -40, D = 5; relative to base_dir.
  const auto dir = std::filesystem::temp_directory_path() / "reckon_series_block_test";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "lead.json") << R"({"A": [[-10]], "B": [[1]], "C": [[-40]], "D": [[5]]})"; }
  rc::SpecContext ctx = uav_context();
  ctx.base_dir = dir;
  const auto ss = rc::parse_compensator_spec("ss:lead.json", ctx);
  const auto tf = rc::parse_compensator_spec("tf:num=0.5,1;den=0.1,1", ctx);
  EXPECT_EQ(ss->spec(), "ss:lead.json");
  for (double w : {0.3, 2.0, 9.0}) {
    const cd a = ss->pilot_view(ctx.plant, 0.2).response(w), b = tf->pilot_view(ctx.plant, 0.2).response(w);
    EXPECT_LT(std::abs(a - b), 1e-12 * std::abs(b)) << w;
  }
  auto ds = ss->discretise(1.0 / 30, 0.2), dtf = tf->discretise(1.0 / 30, 0.2);
  rc::StationFrame f;
  for (int k = 0; k < 40; ++k) {
    f.theta_delayed_rad = 0.02 * std::cos(0.2 * k);
    EXPECT_NEAR(ds->step(f).theta_shown_rad, dtf->step(f).theta_shown_rad, 1e-12) << k;
  }
  { std::ofstream(dir / "late.json") << R"({"A": [[-10]], "B": [[1]], "C": [[-40]], "D": [[5]], "delay_s": 0.1})"; }
  EXPECT_THROW(rc::parse_compensator_spec("ss:late.json", ctx), reckon::InputError);
  expect_field([&] { rc::parse_compensator_spec("ss:none.json", ctx); }, "compensator.file", (dir / "none.json").string(), "missing ss file");
  std::filesystem::remove_all(dir);
}

TEST(DisplayOutput, PredictorWithWashoutReportsEachStage) {
  // theta_pred is the predictor's output (the same design without the
  // washout), theta_shown = theta_D + washout(theta_pred - theta_D): on the
  // first frame after reset the washout passes the difference whole.
  const auto ctx = uav_context();
  auto pw = rc::parse_compensator_spec("predictor:delay=0.2+washout:tau=1", ctx)->discretise(1.0 / 30, 0.2);
  auto p = rc::parse_compensator_spec("predictor:delay=0.2", ctx)->discretise(1.0 / 30, 0.2);
  rc::StationFrame f{0.2, 0.01, 0.02, 0.03, true, true};
  rc::DisplayOutput o = pw->step(f);
  const double pred = p->step(f).theta_pred_rad;
  EXPECT_EQ(o.theta_D_rad, 0.03);
  EXPECT_EQ(o.theta_pred_rad, pred);
  EXPECT_NEAR(o.theta_shown_rad, pred, 1e-15);
  EXPECT_EQ(o.horizon_s, 0.2);
  EXPECT_FALSE(o.stale);
  EXPECT_TRUE(o.link_lost);
  // Held: after 10 s the washout has removed all but e^{-10} of the difference.
  for (int k = 0; k < 300; ++k) o = pw->step(f);
  EXPECT_NEAR(o.theta_shown_rad - o.theta_D_rad, (pred - 0.03) * std::exp(-10.0), 1e-12);
  f.fresh = false;
  EXPECT_TRUE(pw->step(f).stale);
  // A run-time horizon change is reported.
  pw->allow_horizon_changes(0.5);
  pw->set_horizon_s(0.3);
  EXPECT_EQ(pw->step(f).horizon_s, 0.3);
}

TEST(Reset, AtATrimmedFrameThereIsNoStartUpTransient) {
  // The aircraft held 0.05 rad above the trim horizon with the stick at
  // trim: a steady state (theta is a free integrator of q). After reset at
  // that frame every design shows it at once; the estimators reset at zero
  // do not (their transient is what the trim reset removes).
  const auto ctx = uav_context();
  const rc::StationFrame trim{0.0, 0.0, 0.0, 0.05, true, false};
  for (const char* spec : {"predictor:delay=0.2", "predictor:delay=0.2,predict=q", "observer:delay=0.2", "kalman:measure=theta,delay=0.2",
                           "kalman:measure=alpha-q-theta-kalman,delay=0.2", "kalman:measure=theta,delay=0.2+washout:tau=1",
                           "velocity:delay=0.2", "tf:num=0.5,1;den=0.1,1", "washout:tau=1", "none"}) {
    auto d = rc::parse_compensator_spec(spec, ctx)->discretise(1.0 / 30, 0.2);
    d->reset(trim);
    double worst = 0;
    for (int k = 0; k < 90; ++k) worst = std::max(worst, std::abs(d->step(trim).theta_shown_rad - 0.05));
    EXPECT_LT(worst, 1e-12) << spec;
  }
  for (const char* spec : {"predictor:delay=0.2,predict=q", "observer:delay=0.2", "kalman:measure=theta,delay=0.2"}) {
    auto d = rc::parse_compensator_spec(spec, ctx)->discretise(1.0 / 30, 0.2);
    d->reset();
    EXPECT_GT(std::abs(d->step(trim).theta_shown_rad - 0.05), 1e-3) << spec;
  }
  // Lead/lag: its steady state is the DC gain K_d times the pitch.
  auto ll = rc::parse_compensator_spec("leadlag:delay=0.2", ctx);
  auto d = ll->discretise(1.0 / 30, 0.2);
  d->reset(trim);
  rc::LeadLagOptions o;
  o.delay_s = 0.2;
  EXPECT_NEAR(d->step(trim).theta_shown_rad, rc::LeadLag(o).K_d() * 0.05, 1e-14);
}
