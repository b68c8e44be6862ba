#include "identify/loes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "lti/connect.h"
#include "lti/frequency_response.h"
#include "lti/transfer_function.h"

namespace reckon::identify {
namespace {

TEST(Mismatch, OneDecibelEverywhereCostsTwenty) {
  // (20/n) sum 1^2 = 20 for a pure 1 dB gain error.
  std::vector<FrequencyPoint> a, b;
  for (double w : log_spaced(0.1, 10.0, 20)) {
    a.push_back({w, 3.0, -90.0});
    b.push_back({w, 2.0, -90.0});
  }
  EXPECT_NEAR(mismatch_cost(a, b), 20.0, 1e-12);
  // A 10 deg phase error everywhere: 20 * 0.01745 * 100.
  for (auto& f : b) f = {f.w_rad_s, 3.0, -100.0};
  EXPECT_NEAR(mismatch_cost(a, b), 34.9, 1e-9);
}

TEST(Mismatch, GridEndsAndLogSpacing) {
  const auto w = log_spaced(0.1, 10.0, 21);
  EXPECT_DOUBLE_EQ(w.front(), 0.1);
  EXPECT_NEAR(w.back(), 10.0, 1e-12);
  EXPECT_NEAR(w[10], 1.0, 1e-12);
  EXPECT_THROW(log_spaced(0.0, 10.0, 20), InputError);
  EXPECT_THROW(log_spaced(1.0, 0.5, 20), InputError);
}

TEST(Loes, AnalyticResponseAgreesWithTheStateSpace) {
  // The factor-by-factor gain and phase against lti::bode of the realised model.
  const Loes l{2.5, 0.8, 0.45, 3.2, 0.12};
  for (LoesForm form : {LoesForm::pitch_attitude, LoesForm::pitch_rate}) {
    const lti::StateSpace sys = loes_model(l, form);
    const auto w = log_spaced(0.1, 10.0, 20);
    const lti::Bode b = lti::bode(sys, w);
    for (std::size_t i = 0; i < w.size(); ++i) {
      const FrequencyPoint f = loes_response(l, form, w[i]);
      EXPECT_NEAR(f.gain_db, b.mag_db[i], 1e-9);
      EXPECT_NEAR(f.phase_deg, b.phase_deg[i], 1e-7);
    }
  }
}

TEST(Loes, SystemOfTheLoesFormPlusDelayIsReturnedExactly) {
  for (LoesForm form : {LoesForm::pitch_attitude, LoesForm::pitch_rate}) {
    for (const Loes truth : {Loes{1.7, 1.4, 0.62, 2.9, 0.15}, Loes{0.4, 0.55, 0.35, 5.5, 0.08},
                             Loes{12.0, 2.2, 1.1, 1.3, 0.0}}) {
      // The fit is given a theta model in both cases: a q form is fitted to s theta.
      lti::StateSpace theta = loes_model(truth, LoesForm::pitch_attitude);
      const LoesFit fit = fit_loes(theta, form);
      SCOPED_TRACE(to_string(form));
      EXPECT_NEAR(fit.loes.K, truth.K, 1e-6 * truth.K);
      EXPECT_NEAR(fit.loes.T_theta2_s, truth.T_theta2_s, 1e-6);
      EXPECT_NEAR(fit.loes.zeta_sp, truth.zeta_sp, 1e-6);
      EXPECT_NEAR(fit.loes.omega_sp_rad_s, truth.omega_sp_rad_s, 1e-6);
      EXPECT_NEAR(fit.loes.tau_e_s, truth.tau_e_s, 1e-7);
      EXPECT_LT(fit.mismatch, 1e-9);
    }
  }
}

TEST(Loes, FastFirstOrderLagAppearsAsItsTimeConstantOfDelay) {
  // 1/(T s + 1) with T small has phase -atan(wT) ~ -wT: tau_e ~ T. A 20 ms
  // lag below 10 rad/s deviates from a pure delay by (wT)^3/3 in phase and
  // loses up to 0.17 dB of gain, which the other terms partly absorb: tau_e
  // is within 10 % of T (5.4 % measured), omega_sp within 2 %.
  const Loes truth{1.7, 1.4, 0.62, 2.9, 0.05};
  const double T = 0.02;
  lti::TransferFunction lag;
  lag.num = lti::Vector{{1.0}};
  lag.den = lti::Vector{{T, 1.0}};
  const lti::StateSpace hos = lti::series(lti::to_state_space(lag), loes_model(truth, LoesForm::pitch_attitude));
  const LoesFit fit = fit_loes(hos, LoesForm::pitch_attitude);
  EXPECT_NEAR(fit.loes.tau_e_s, truth.tau_e_s + T, 0.1 * T);
  EXPECT_NEAR(fit.loes.omega_sp_rad_s, truth.omega_sp_rad_s, 0.02 * truth.omega_sp_rad_s);
  EXPECT_LT(fit.mismatch, 1.0);
}

TEST(Loes, FormNames) {
  EXPECT_EQ(parse_loes_form("theta"), LoesForm::pitch_attitude);
  EXPECT_EQ(parse_loes_form("q"), LoesForm::pitch_rate);
  EXPECT_THROW(parse_loes_form("alpha"), InputError);
}

}  // namespace
}  // namespace reckon::identify
