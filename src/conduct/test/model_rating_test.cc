// The ratings a model can give: each branch of the PIO mapping, and the
// Cooper-Harper rating of eq. 2.16 on the loop flown.
#include <gtest/gtest.h>

#include <cmath>

#include "conduct/model_rating.h"
#include "hq/bandwidth.h"
#include "studies/hq_loop.h"

namespace reckon::conduct {
namespace {

FlownPass pass_with(int qualifying, int run, int growing, double adequate) {
  FlownPass p;
  p.oscillation.qualifying_half_cycles = qualifying;
  p.oscillation.longest_run = run;
  p.oscillation.longest_growing = growing;
  p.oscillation.largest_peak_rad = 0.05;
  p.percent_adequate = adequate;
  p.percent_desired = adequate / 2;
  return p;
}

TEST(ModelRating, EveryBranchOfThePioTree) {
  FlownPass diverged = pass_with(0, 0, 0, 10);
  diverged.diverged = true;
  EXPECT_EQ(predict_pio(diverged, std::nullopt, std::nullopt).rating, 6);
  EXPECT_EQ(predict_pio(pass_with(9, 6, 4, 30), std::nullopt, std::nullopt).rating, 5);
  EXPECT_EQ(predict_pio(pass_with(9, 8, 2, 30), std::nullopt, std::nullopt).rating, 4);
  EXPECT_EQ(predict_pio(pass_with(3, 2, 1, 30), std::nullopt, std::nullopt).rating, 3);  // performance compromised
  EXPECT_EQ(predict_pio(pass_with(3, 2, 1, 70), std::nullopt, std::nullopt).rating, 2);
  EXPECT_EQ(predict_pio(pass_with(1, 1, 1, 70), std::nullopt, std::nullopt).rating, 1);
  // A resonance above 3 dB turns "no motion" into 2, and changes nothing else.
  EXPECT_EQ(predict_pio(pass_with(0, 0, 0, 70), 2.9, 1).rating, 1);
  EXPECT_EQ(predict_pio(pass_with(0, 0, 0, 70), 4.0, 2).rating, 2);
  EXPECT_EQ(predict_pio(pass_with(0, 0, 0, 70), 30.0, 3).rating, 2);
  EXPECT_EQ(predict_pio(pass_with(3, 2, 1, 30), 30.0, 3).rating, 3);
  EXPECT_EQ(predict_pio(pass_with(9, 6, 4, 30), 9.0, 3).rating, 5);
}

TEST(ModelRating, CooperHarperIsEquation216OnTheLoopFlown) {
  studies::ModelSource src;
  src.aircraft = "utility-uav";
  const studies::LoadedModel m = studies::load_model(src);
  ModelRater rater(m);
  // At no added delay: the Utility UAV's omega_BW is 2.6338851167518587
  // rad/s (checked against GNU Octave by tests/install), Level-2 CHR.
  const PredictedCooperHarper c0 = rater.cooper_harper("none", 0.0);
  EXPECT_EQ(c0.source, "bandwidth eq. 2.16");
  ASSERT_TRUE(c0.omega_bw_rad_s && c0.tau_p_s);
  EXPECT_NEAR(*c0.omega_bw_rad_s, 2.6338851167518587, 1e-9);
  EXPECT_NEAR(c0.regression, 3.8 - 0.27 * *c0.omega_bw_rad_s + 5.7 * *c0.tau_p_s, 1e-12);
  EXPECT_EQ(c0.rating, static_cast<int>(std::lround(c0.regression)));
  // More delay: a worse rating (tau_p grows by about the delay: 5.7 x 0.2 = 1.1).
  const PredictedCooperHarper c200 = rater.cooper_harper("none", 0.2);
  EXPECT_GT(c200.regression, c0.regression + 0.5);
  EXPECT_NEAR(c200.regression, 3.8 - 0.27 * *c200.omega_bw_rad_s + 5.7 * *c200.tau_p_s, 1e-12);
  // With the state predictor the loop's criterion is that of its pilot view
  // (compensate's pilot_view): eq. 2.16 on it, whatever it predicts. (For
  // the Utility UAV at 200 ms it predicts no improvement: the predictor
  // raises omega_BW but also tau_p; docs/conduct.md discusses this.)
  const PredictedCooperHarper p200 = rater.cooper_harper("predictor", 0.2);
  ASSERT_TRUE(p200.omega_bw_rad_s && p200.tau_p_s);
  EXPECT_GT(*p200.omega_bw_rad_s, *c200.omega_bw_rad_s);
  EXPECT_NEAR(p200.regression, 3.8 - 0.27 * *p200.omega_bw_rad_s + 5.7 * *p200.tau_p_s, 1e-12);
  // The verdict: a diverged pass is 10 whatever the criterion says.
  FlownPass p = pass_with(0, 0, 0, 80);
  p.compensation = "none";
  p.achieved_delay_s = 0.0;
  const PassVerdict v = rater.rate(p);
  EXPECT_EQ(v.kind, PassVerdict::Kind::rated);
  EXPECT_EQ(v.cooper_harper, c0.rating);
  EXPECT_NE(v.comment.find("eq. 2.16"), std::string::npos) << v.comment;
  p.diverged = true;
  EXPECT_EQ(rater.rate(p).cooper_harper, 10);
  EXPECT_EQ(rater.rate(p).pio, 6);
}

}  // namespace
}  // namespace reckon::conduct
