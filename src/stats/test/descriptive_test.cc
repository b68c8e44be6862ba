// Descriptive statistics and the thesis's confidence-interval convention.
#include "stats/descriptive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "stats/student_t.h"

namespace reckon::stats {
namespace {

TEST(StudentT, ThesisUsesAThreeDecimalPrintedTable) {
  // README of data/thesis: 2.920 (n = 3), 2.132 (n = 5), 2.015 (n = 6).
  EXPECT_DOUBLE_EQ(t_quantile(0.95, 2, TConvention::printed_table), 2.920);
  EXPECT_DOUBLE_EQ(t_quantile(0.95, 4, TConvention::printed_table), 2.132);
  EXPECT_DOUBLE_EQ(t_quantile(0.95, 5, TConvention::printed_table), 2.015);
  // Exact quantiles, checked with Octave (fzero on betainc).
  EXPECT_NEAR(t_quantile(0.95, 2), 2.9199855804, 1e-9);
  EXPECT_NEAR(t_quantile(0.95, 5), 2.0150483733, 1e-9);
  EXPECT_NEAR(t_quantile(0.95, 1), 6.3137515147, 1e-9);
  EXPECT_THROW(t_quantile(0.95, 0), InputError);
  EXPECT_THROW(t_quantile(1.0, 3), InputError);
}

TEST(Describe, TableF2AllResearchPilots) {
  // Table F.1 tau_d,max and the RP row of Table F.2, to the printed digits.
  const Descriptive d = describe({200, 166, 266, 266, 200, 233});
  EXPECT_EQ(d.n, 6u);
  EXPECT_NEAR(*d.mean, 221.8333, 5e-5);
  EXPECT_EQ(*d.min, 166);
  EXPECT_EQ(*d.max, 266);
  EXPECT_NEAR(*d.std, 40.2414, 5e-5);
  EXPECT_NEAR(*d.lower_ci, 188.7300, 5e-5);
  EXPECT_NEAR(*d.upper_ci, 254.9367, 5e-5);
  EXPECT_TRUE(d.undefined.empty());
}

TEST(Describe, ExactQuantileMissesTableF2InTheFourthDecimal) {
  const Descriptive d = describe({200, 166, 266, 266, 200, 233}, {0.90, TConvention::exact});
  EXPECT_NEAR(*d.lower_ci, 188.7292, 5e-5);  // README: exact t would print 188.7292/254.9375
  EXPECT_NEAR(*d.upper_ci, 254.9375, 5e-5);
}

TEST(Describe, TableF2PilotGroupOfThree) {
  const Descriptive d = describe({200, 166, 266});
  EXPECT_NEAR(*d.mean, 210.6667, 5e-5);
  EXPECT_NEAR(*d.std, 50.8462, 5e-5);
  EXPECT_NEAR(*d.lower_ci, 124.9470, 5e-5);
  EXPECT_NEAR(*d.upper_ci, 296.3863, 5e-5);
}

TEST(Describe, ZeroVarianceGivesAZeroWidthInterval) {
  const Descriptive d = describe({3, 3, 3, 3, 3, 3});  // F.11 RP 67 ms
  EXPECT_EQ(*d.std, 0.0);
  EXPECT_EQ(*d.lower_ci, 3.0);
  EXPECT_EQ(*d.upper_ci, 3.0);
}

TEST(Describe, SingleValueLeavesStdAndIntervalUndefined) {
  const Descriptive d = describe({4.5});
  EXPECT_EQ(d.n, 1u);
  EXPECT_EQ(*d.mean, 4.5);
  EXPECT_FALSE(d.std.has_value());
  EXPECT_FALSE(d.lower_ci.has_value());
  EXPECT_FALSE(d.upper_ci.has_value());
  EXPECT_NE(d.undefined.find("N = 1"), std::string::npos);
}

TEST(Describe, EmptySampleIsUndefinedNotNaN) {
  const Descriptive d = describe({});
  EXPECT_EQ(d.n, 0u);
  EXPECT_FALSE(d.mean.has_value());
  EXPECT_FALSE(d.undefined.empty());
}

TEST(Describe, RejectsNonFiniteValuesAndBadConfidence) {
  EXPECT_THROW(describe({1.0, NAN}), InputError);
  EXPECT_THROW(describe({1.0, INFINITY}), InputError);
  EXPECT_THROW(describe({1.0, 2.0}, {1.5, TConvention::exact}), InputError);
}

}  // namespace
}  // namespace reckon::stats
