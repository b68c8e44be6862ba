// Welch's t-test against independent answers computed with GNU Octave
// (t, Welch-Satterthwaite df, two-sided p via betainc).
#include "stats/welch.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace reckon::stats {
namespace {

TEST(Welch, TextbookExampleUnequalVariances) {
  // The Welch's t-test example of Wikipedia (samples A1, A2): t = -2.46,
  // df = 25.0, p = 0.021. Octave: -2.4553563983, 24.9885292902, 0.0213780015.
  const std::vector<double> a = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1, 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
  const std::vector<double> b = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0, 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
  const WelchResult r = welch_t_test(a, b, 0.05);
  EXPECT_NEAR(*r.t, -2.4553563983, 1e-9);
  EXPECT_NEAR(*r.df, 24.9885292902, 1e-8);
  EXPECT_NEAR(*r.p_value, 0.0213780015, 1e-9);
  EXPECT_TRUE(*r.significant);
}

TEST(Welch, ThesisPilotsAndFtesToleratedTheSameMaximumDelay) {
  // Appendix F.2.2.1: "the FTE tau_d,max was equal to the pilot tau_d,max
  // with 90% confidence". Octave: t = -0.6381531231, df = 3.4309909560,
  // p = 0.5634458124.
  const WelchResult r = welch_t_test({200, 166, 266}, {266, 200, 233}, 0.10);
  EXPECT_NEAR(*r.t, -0.6381531231, 1e-9);
  EXPECT_NEAR(*r.df, 3.4309909560, 1e-8);
  EXPECT_NEAR(*r.p_value, 0.5634458124, 1e-9);
  EXPECT_FALSE(*r.significant);
}

TEST(Welch, ConstantSamplesWithDifferentMeansAreDifferent) {
  // Baseline CHR at 33 ms: pilots 6, 6, 6 and FTEs 5, 5, 5 (Table F.3); the
  // thesis found them different. t is infinite, so it is left empty.
  const WelchResult r = welch_t_test({6, 6, 6}, {5, 5, 5});
  EXPECT_FALSE(r.t.has_value());
  EXPECT_EQ(*r.p_value, 0.0);
  EXPECT_TRUE(*r.significant);
  EXPECT_NE(r.note.find("infinite"), std::string::npos);
}

TEST(Welch, ConstantEqualSamplesAreNotDifferent) {
  const WelchResult r = welch_t_test({3, 3, 3}, {3, 3, 3});
  EXPECT_FALSE(r.t.has_value());
  EXPECT_FALSE(r.p_value.has_value());
  EXPECT_FALSE(*r.significant);
}

TEST(Welch, OneConstantSampleUsesTheOtherSamplesDf) {
  const WelchResult r = welch_t_test({3, 3, 3}, {2, 3, 4});
  EXPECT_NEAR(*r.t, 0.0, 1e-12);
  EXPECT_NEAR(*r.df, 2.0, 1e-12);
}

TEST(Welch, SingleValueIsUndefined) {
  const WelchResult r = welch_t_test({3}, {2, 3, 4});
  EXPECT_FALSE(r.t.has_value());
  EXPECT_FALSE(r.significant.has_value());
  EXPECT_FALSE(r.note.empty());
  EXPECT_THROW(welch_t_test({1, 2}, {1, 2}, 0.0), InputError);
}

}  // namespace
}  // namespace reckon::stats
