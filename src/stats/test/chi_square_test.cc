// Chi-square: textbook contingency tables checked with Octave, and the
// thesis's overall comparisons.
#include "stats/chi_square.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace reckon::stats {
namespace {

TEST(ChiSquare, TwoByTwoIndependence) {
  // Expected 25 in every cell: chi^2 = 4 * 5^2 / 25 = 4, df 1, p = 0.0455002639.
  const ChiSquareResult r = chi_square_independence({{20, 30}, {30, 20}}, 0.05);
  EXPECT_NEAR(*r.statistic, 4.0, 1e-12);
  EXPECT_EQ(*r.df, 1.0);
  EXPECT_NEAR(*r.p_value, 0.0455002639, 1e-9);
  EXPECT_TRUE(*r.significant);
}

TEST(ChiSquare, TwoByThreeIndependence) {
  // Octave: chi^2 = 4.5021645022, p = 0.1052852178 (df 2); critical 4.6051701860 at 90 %.
  const ChiSquareResult r = chi_square_independence({{10, 20, 30}, {20, 15, 25}}, 0.10);
  EXPECT_NEAR(*r.statistic, 4.5021645022, 1e-9);
  EXPECT_EQ(*r.df, 2.0);
  EXPECT_NEAR(*r.p_value, 0.1052852178, 1e-9);
  EXPECT_NEAR(*r.critical, 4.6051701860, 1e-9);
  EXPECT_FALSE(*r.significant);
}

TEST(ChiSquare, DegenerateTables) {
  EXPECT_THROW(chi_square_independence({{1, 2}}), InputError);
  EXPECT_THROW(chi_square_independence({{1, -2}, {3, 4}}), InputError);
  const ChiSquareResult r = chi_square_independence({{0, 0}, {3, 4}});
  EXPECT_FALSE(r.statistic.has_value());
  EXPECT_FALSE(r.note.empty());
}

TEST(ChiSquare, FewerThanFiveLevelsCarriesTheThesisWarning) {
  const ChiSquareResult r = chi_square_compare({{"67", {2, 3, 3}, {3, 3, 4}}, {"100", {2, 3, 3}, {3, 3, 3}},
                                                {"133", {3, 3, 3}, {3, 3, 2}}});
  EXPECT_TRUE(r.statistic.has_value());
  EXPECT_NE(r.note.find("T = 3 < 5"), std::string::npos);
}

}  // namespace
}  // namespace reckon::stats
