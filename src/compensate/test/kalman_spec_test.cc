// Kalman predictors of Section 5.5 (eq. 5.1-5.11), the spec parser and the
// perturbed predictor models of Section 3.3.3.1 / Table D.4 (their
// Bandwidth and Neal-Smith are tested in tests/compensated_hq_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "compensate/kalman_predictor.h"
#include "compensate/spec.h"
#include "airframe/turbulence.h"
#include "lti/frequency_response.h"

namespace rc = reckon::compensate;
namespace lti = reckon::lti;
using cd = std::complex<double>;

namespace {
reckon::airframe::Aircraft uav() { return reckon::airframe::load_catalogue_aircraft("utility-uav"); }
rc::SpecContext context(const std::string& name) {
  const auto ac = reckon::airframe::load_catalogue_aircraft(name);
  return {ac.pilot_model(), ac, {}};
}
}  // namespace

TEST(Turbulence, Eq51PolesZerosAndGain) {
  // The Kalman design's filter (airframe's factored eq. 5.1) at the thesis'
  // V = 69.7 ft/s, L = 500 ft, sigma_w = 1 ft/s, in SI.
  const rc::KalmanPredictorOptions o;
  const lti::StateSpace f = reckon::airframe::turbulence_filter(o.turbulence, 69.7 * 0.3048);
  const double a = 69.7 / 500;
  Eigen::VectorXcd p = f.A().eigenvalues();
  std::vector<double> re;
  for (auto v : p) re.push_back(v.real());
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -11.1 * a, 1e-12);
  EXPECT_NEAR(re[1], -1.22 * a, 1e-12);
  EXPECT_NEAR(re[2], -0.48 * a, 1e-12);
  // criteria.md 4.3: thesis case gain constant 0.4651 sigma_w (sigma_w = 1 ft/s).
  const double dc = std::abs(lti::freq_response(f, 1e-9));
  EXPECT_NEAR(dc * (0.48 * 1.22 * 11.1 * a * a * a) / (0.38 * 7.7 * a * a), 0.4651 * 0.3048, 5e-4 * 0.3048);
}

TEST(Kalman, GainMatchesAnIndependentSolutionOfEq59) {
  // GNU Octave 8 (control 3.x), its own zpk realisation of eq. 5.1 and lqe():
  //   A, B = utility-uav pilot_model; Bg = [A11; A21; 0]/69.7 (per ft/s);
  //   Aa = [A Bg*Cz; 0 Az]; G = [0 B; Bz 0]; Q = .01 I; R in rad^2.
  // The x rows of L do not depend on the filter's state basis.
  const auto ac = uav();
  rc::KalmanPredictorOptions o;
  o.variant = rc::KalmanVariant::theta_kalman;
  const rc::KalmanDesign d = rc::design_kalman(ac, rc::section55_model(ac, o.variant), o);
  const double theta_only[3] = {16.0136527416, 179.847655974, 18.9656350256};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.L(i, 0), theta_only[i], 1e-6 * std::abs(theta_only[i])) << i;
  EXPECT_NEAR(d.P(0, 0), 0.00015782568579, 1e-9);
  EXPECT_NEAR(d.P(1, 1), 0.0505701823631, 1e-7);
  o.variant = rc::KalmanVariant::alpha_q_theta_kalman;
  const rc::KalmanDesign d3 = rc::design_kalman(ac, rc::section55_model(ac, o.variant), o);
  const double L3[3][3] = {{0.228653665867, 2.46188877044, 0.243873802113},
                           {3.69283315566, 273.799845792, 1.44473248074},
                           {0.243873802113, 0.963154987159, 1.19937034988}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(d3.L(i, j), L3[i][j], 1e-6 * std::abs(L3[i][j]) + 1e-9) << i << "," << j;
  // Eq. 5.9 residual and stability of the filter.
  const lti::Matrix A = d3.augmented.A();
  const lti::Matrix res = A * d3.P + d3.P * A.transpose() + d3.G * d3.Q * d3.G.transpose() -
                          d3.P * d3.C.transpose() * d3.R.inverse() * d3.C * d3.P;
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-9);
  for (auto e : (A - d3.L * d3.C).eigenvalues()) EXPECT_LT(e.real(), 0.0);
}

TEST(Kalman, FourVariantsBuildAndRestoreTheDelayFreeLoopAtLowFrequency) {
  const auto ac = uav();
  const lti::StateSpace plant = ac.pilot_model();
  // (alpha_q integrates a predicted q and so keeps a transient offset: its
  // closed form is StatePredictor.IntegratedPitchRateCarriesTheTransientOffset.)
  for (auto v : {rc::KalmanVariant::alpha_q_theta, rc::KalmanVariant::theta_kalman, rc::KalmanVariant::alpha_q_theta_kalman}) {
    rc::KalmanPredictorOptions o;
    o.variant = v;
    o.delay_s = 0.133;
    const auto p = rc::make_section55_predictor(ac, o);
    const lti::DelayedSystem view = std::visit([&](const auto& x) { return x.pilot_view(plant, 0.133); }, p);
    for (double w : {0.3, 1.0}) {
      const cd g0 = lti::freq_response(plant, w);
      EXPECT_LT(std::abs(view.response(w) - g0) / std::abs(g0), 0.02) << rc::to_string(v) << " w=" << w;
    }
  }
  EXPECT_THROW(rc::parse_kalman_variant("beta"), reckon::InputError);
}

TEST(Spec, ParsesTheIssueExamples) {
  const rc::SpecContext ctx = context("utility-uav");
  for (const char* s : {"predictor:delay=0.2", "leadlag:method=crane,wc=3.5,delay=0.2", "kalman:measure=theta,delay=0.2", "washout:tau=1",
                        "none", "velocity:delay=0.1", "observer:delay=0.2,measure=theta", "predictor+washout:tau=1",
                        "predictor:delay=0.2,washout=1,deadband=on", "kalman:measure=alpha-q-theta-kalman,delay=0.1,q=0.02,r=0.1/0.1/0.1"}) {
    const auto c = rc::parse_compensator_spec(s, ctx);
    ASSERT_TRUE(c) << s;
    EXPECT_NO_THROW(c->pilot_view(ctx.plant, 0.2)) << s;
    EXPECT_NO_THROW(c->discretise(1.0 / 30, 0.2)) << s;
    // The canonical text parses to the same thing.
    EXPECT_EQ(rc::parse_compensator_spec(c->spec(), ctx)->spec(), c->spec()) << s;
  }
  EXPECT_EQ(rc::parse_compensator_spec("predictor:delay=0.2", ctx)->spec(), "predictor:delay=0.2,deadband=off,limits=off,predict=theta");
  // auto delay compensates the loop's additional delay
  EXPECT_DOUBLE_EQ(rc::parse_compensator_spec("predictor", ctx)->compensated_delay_s(0.3), 0.3);
  EXPECT_DOUBLE_EQ(rc::parse_compensator_spec("predictor:delay=0.1", ctx)->compensated_delay_s(0.3), 0.1);
}

TEST(Spec, BadSpecsNameFieldAndValue) {
  const rc::SpecContext ctx = context("utility-uav");
  struct Case {
    const char* spec;
    const char* field;
    const char* value;
  };
  for (const Case& c : {Case{"predicter:delay=0.2", "compensator", "predicter:delay=0.2"},
                        Case{"predictor:delay=abc", "compensator.delay", "abc"},
                        Case{"predictor:delay=-0.1", "compensator.delay", "-0.1"},
                        Case{"predictor:dealy=0.2", "compensator.dealy", "0.2"},
                        Case{"predictor:delay", "compensator", "predictor:delay"},
                        Case{"leadlag:method=crane,wc=3.5,delay=0.3", "delay", "0.3"},
                        Case{"leadlag:method=magic", "compensator.method", "magic"},
                        Case{"kalman:measure=beta", "compensator.measure", "beta"},
                        Case{"predictor:model=/no/such.toml", "compensator.model", "/no/such.toml"},
                        Case{"predictor:predict=beta,delay=0.1", "compensator.predict", "beta"},
                        Case{"washout:tau=0", "compensator.washout", "0"},
                        Case{"", "compensator", "\"\""},
                        Case{"leadlag+washout:tau=1", "compensator", "leadlag+washout:tau=1"}}) {
    try {
      rc::parse_compensator_spec(c.spec, ctx);
      ADD_FAILURE() << c.spec << " was accepted";
    } catch (const reckon::InputError& e) {
      EXPECT_EQ(e.field(), c.field) << c.spec << ": " << e.what();
      EXPECT_EQ(e.value(), c.value) << c.spec << ": " << e.what();
    }
  }
  // kalman without an aircraft
  rc::SpecContext bare{ctx.plant, std::nullopt, {}};
  EXPECT_THROW(rc::parse_compensator_spec("kalman:measure=theta", bare), reckon::InputError);
}

TEST(Spec, WashoutAloneLeavesTheViewAndWashesOutAPredictor) {
  const rc::SpecContext ctx = context("utility-uav");
  const auto w = rc::parse_compensator_spec("washout:tau=1", ctx);
  for (double wr : {0.5, 3.0})
    EXPECT_NEAR(std::abs(w->pilot_view(ctx.plant, 0.2).response(wr) - lti::freq_response(ctx.plant, wr, 0.2)), 0.0, 1e-12);
  // Predictor + washout: at high frequency the predictor's view, at low
  // frequency the delayed plant (theta_D + W (theta_pred - theta_D)).
  const auto p = rc::parse_compensator_spec("predictor:delay=0.2", ctx);
  const auto pw = rc::parse_compensator_spec("predictor:delay=0.2+washout:tau=1", ctx);
  const double wr = 2.0;
  const cd W = cd(0, wr) / cd(1.0, wr);
  const cd expect = (1.0 - W) * lti::freq_response(ctx.plant, wr, 0.2) + W * p->pilot_view(ctx.plant, 0.2).response(wr);
  EXPECT_NEAR(std::abs(pw->pilot_view(ctx.plant, 0.2).response(wr) - expect), 0.0, 1e-12);
}

TEST(Spec, StationStepOfThePredictorWithWashout) {
  // Discrete face through the spec: with theta_pred == theta_D (no stick,
  // states at rest) the shown pitch is theta_D.
  const rc::SpecContext ctx = context("utility-uav");
  auto d = rc::parse_compensator_spec("predictor:delay=0.2+washout:tau=1", ctx)->discretise(1.0 / 30, 0.2);
  rc::StationFrame f;
  f.theta_delayed_rad = 0.0;
  EXPECT_DOUBLE_EQ(d->step(f).theta_shown_rad, 0.0);
  f.stick = 0.1;  // a stick step shows the predicted change at once
  EXPECT_GT(d->step(f).theta_shown_rad, 0.0);
}

namespace {
// Phase (deg) of a view at w, continued.
double phase_deg(const lti::DelayedSystem& s, double w) {
  return s.bode({w}).phase_deg[0];
}
}  // namespace

TEST(Compensated, F8AndVraReturnToTheDelayFreeLoopWithThePredictor) {
  // Figures 3.46-3.53: with the state predictor compensating the added
  // delay, the loop's phase near crossover returns to the delay-free one.
  for (const char* name : {"f8-dfbw-landing:sas", "vra-105", "vra-75"}) {
    const rc::SpecContext ctx = context(name);
    const auto comp = rc::parse_compensator_spec("predictor", ctx);
    for (double delay : {0.1, 0.2}) {
      const lti::DelayedSystem free(ctx.plant, 0.0), delayed(ctx.plant, delay);
      const lti::DelayedSystem fixed = comp->pilot_view(ctx.plant, delay);
      for (double w : {1.0, 2.0, 3.0}) {
        const double ref = phase_deg(free, w);
        EXPECT_GT(std::abs(phase_deg(delayed, w) - ref), 0.9 * w * delay * 180 / std::numbers::pi) << name;
        EXPECT_LT(std::abs(phase_deg(fixed, w) - ref), 0.25 * w * delay * 180 / std::numbers::pi) << name << " " << delay << " " << w;
      }
    }
  }
}

#include "compensate/sensitivity.h"

TEST(Sensitivity, TableD4IsTheFullFactorialOfTheCmPerturbations) {
  // Table D.4 flew every sign combination of Cm_alpha, Cm_q, Cm_delta_e
  // +/-20%: eight distinct predictor models, each with M_alpha, M_q and
  // M_delta_e scaled by its factors (they are linear in the Cm's, eq. A.4-A.8).
  const auto ac = reckon::airframe::load_catalogue_aircraft("utility-uav");
  const auto d4 = rc::table_d4_perturbations(ac, 0.2);
  ASSERT_EQ(d4.size(), 8u);
  std::set<std::vector<double>> seen;
  for (const auto& p : d4) {
    ASSERT_EQ(p.factors.size(), 3u);
    seen.insert(p.factors);
    for (double k : p.factors) EXPECT_TRUE(std::abs(k - 0.8) < 1e-12 || std::abs(k - 1.2) < 1e-12);
    EXPECT_NEAR(p.aircraft.derivatives.M_q_per_s, p.factors[1] * ac.derivatives.M_q_per_s, 1e-9 * std::abs(ac.derivatives.M_q_per_s));
    EXPECT_NEAR(p.aircraft.derivatives.M_delta_e_per_s2, p.factors[2] * ac.derivatives.M_delta_e_per_s2, 1e-9 * std::abs(ac.derivatives.M_delta_e_per_s2));
  }
  EXPECT_EQ(seen.size(), 8u);
  // One at a time: the other two Cm's untouched.
  const auto one = rc::derivative_perturbations(ac, 0.2);
  ASSERT_EQ(one.size(), 6u);
  EXPECT_EQ(one[2].parameter, "Cm_q");
  EXPECT_DOUBLE_EQ(one[2].aircraft.stability_derivatives->Cm_alpha, ac.stability_derivatives->Cm_alpha);
  EXPECT_DOUBLE_EQ(one[2].aircraft.stability_derivatives->Cm_q, 0.8 * ac.stability_derivatives->Cm_q);
  // VRA is given by literal factors: no Cm's to perturb.
  EXPECT_TRUE(rc::table_d4_perturbations(reckon::airframe::load_catalogue_aircraft("vra-105"), 0.2).empty());
  EXPECT_THROW(rc::derivative_perturbations(ac, 1.0), reckon::InputError);
}

TEST(Sensitivity, LiteralFactorPerturbationsChangeOnlyTheirFactor) {
  // The predictor's model of "omega_sp * 1.5" has omega_sp 1.5 times the
  // aircraft's and the other literal factors unchanged (Section 3.3.3.1).
  const auto ac = reckon::airframe::load_catalogue_aircraft("vra-105");
  const auto lf = ac.literal_factors();
  const auto ps = rc::literal_factor_perturbations(ac, 0.5);
  ASSERT_EQ(ps.size(), 8u);
  const auto w = ps[1].aircraft.literal_factors();
  EXPECT_EQ(ps[1].parameter, "omega_sp");
  EXPECT_NEAR(w.omega_sp_rad_s, 1.5 * lf.omega_sp_rad_s, 1e-9);
  EXPECT_NEAR(w.zeta_sp, lf.zeta_sp, 1e-9);
  EXPECT_NEAR(w.T_theta2_s, lf.T_theta2_s, 1e-9);
  EXPECT_NEAR(w.K_theta, lf.K_theta, 1e-9 * std::abs(lf.K_theta));
  const auto k = ps[6].aircraft.literal_factors();  // K_theta * 0.5
  EXPECT_EQ(ps[6].parameter, "K_theta");
  EXPECT_NEAR(k.K_theta, 0.5 * lf.K_theta, 1e-9 * std::abs(lf.K_theta));
  EXPECT_NEAR(k.omega_sp_rad_s, lf.omega_sp_rad_s, 1e-9);
}

#include <filesystem>
#include <fstream>
#include <sstream>

#include "airframe/aircraft_toml.h"
#include "common/data_dir.h"

TEST(Spec, PredictorFromAnotherModelFile) {
  // predictor:delay=0.2,model=FILE: phi, Gamma from a perturbed aircraft
  // (Cm_q * 1.2), compensating the nominal one; relative paths resolve
  // against SpecContext::base_dir.
  std::ifstream in(reckon::data_dir() / "aircraft" / "utility-uav.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  const std::string from = "Cm_q_per_rad = -24.0", to = "Cm_q_per_rad = -28.8";
  ASSERT_NE(toml.find(from), std::string::npos);
  toml.replace(toml.find(from), from.size(), to);
  const auto dir = std::filesystem::temp_directory_path() / "reckon_compensate_test";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "perturbed.toml") << toml; }
  rc::SpecContext ctx = context("utility-uav");
  ctx.base_dir = dir;
  const auto c = rc::parse_compensator_spec("predictor:delay=0.2,model=perturbed.toml", ctx);
  EXPECT_EQ(c->spec(), "predictor:delay=0.2,model=perturbed.toml,deadband=off,limits=off,predict=theta");
  const auto perturbed = reckon::airframe::load_aircraft_toml(dir / "perturbed.toml");
  rc::StatePredictorOptions o;
  o.delay_s = 0.2;
  const rc::StatePredictor p(perturbed.pilot_model(), o), nominal(ctx.plant, o);
  const cd a = c->pilot_view(ctx.plant, 0.2).response(2.0);
  EXPECT_NEAR(std::abs(a - p.pilot_view(ctx.plant, 0.2).response(2.0)), 0.0, 1e-12);
  EXPECT_GT(std::abs(a - nominal.pilot_view(ctx.plant, 0.2).response(2.0)), 1e-3);
  std::filesystem::remove_all(dir);
}
