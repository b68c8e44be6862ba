// The Level-crossing search of `reckon study` on criteria whose crossings
// are known in closed form: bracketed on the grid, refined to the tolerance,
// the at-zero, beyond-grid and undefined cases told apart.
#include <gtest/gtest.h>

#include <cmath>

#include "studies/study.h"

namespace reckon::studies {
namespace {

const std::vector<double> kGrid = {0.0, 0.05, 0.1, 0.15, 0.2};

// Level 1 below 0.0613 s, 2 below 0.1379 s, then 3.
std::optional<int> staircase(double d) { return d < 0.0613 ? 1 : (d < 0.1379 ? 2 : 3); }

std::vector<std::optional<int>> on_grid(const std::function<std::optional<int>(double)>& f) {
  std::vector<std::optional<int>> v;
  for (double d : kGrid) v.push_back(f(d));
  return v;
}

TEST(StudyCrossing, BisectionFindsEachBoundaryToTheTolerance) {
  for (const auto& [level, want] : {std::pair{2, 0.0613}, std::pair{3, 0.1379}}) {
    const LevelCrossing c = find_level_crossing("x", level, kGrid, on_grid(staircase), staircase, {}, 2.5e-4);
    ASSERT_EQ(c.status, "found");
    ASSERT_TRUE(c.delay_s);
    EXPECT_NEAR(*c.delay_s, want, 2.5e-4);
    EXPECT_LE(c.bracket_lo_s, want);
    EXPECT_GE(c.bracket_hi_s, want);
    EXPECT_LE(c.bracket_hi_s - c.bracket_lo_s, 2.5e-4);
    EXPECT_LT(c.grid_lo_s, *c.delay_s);  // between the grid points either side
    EXPECT_GT(c.grid_hi_s, *c.delay_s);
    EXPECT_NEAR(c.grid_hi_s - c.grid_lo_s, 0.05, 1e-12);
  }
}

TEST(StudyCrossing, BrentOnTheContinuousQuantity) {
  // HQR = 3 + 10 d: the 3.5 boundary at d = 0.05 exactly... placed off-grid: 3 + 7 d -> 0.0714286.
  auto hqr = [](double d) { return 3.0 + 7.0 * d; };
  auto level = [&](double d) -> std::optional<int> { return hqr_level(hqr(d)); };
  const LevelCrossing c = find_level_crossing("ocm", 2, kGrid, on_grid(level), level,
                                              [&](double d) { return hqr(d) - 3.5; }, 2.5e-4);
  ASSERT_EQ(c.status, "found");
  EXPECT_EQ(c.method, "brent");
  EXPECT_NEAR(*c.delay_s, 0.5 / 7.0, 1.25e-4);
}

TEST(StudyCrossing, AtZeroBeyondGridAndUndefined) {
  auto worse = [](double) -> std::optional<int> { return 2; };
  EXPECT_EQ(find_level_crossing("x", 2, kGrid, on_grid(worse), worse, {}, 1e-4).status, "at_zero");
  EXPECT_EQ(find_level_crossing("x", 3, kGrid, on_grid(worse), worse, {}, 1e-4).status, "beyond_grid");
  auto gone = [](double d) -> std::optional<int> {
    if (d > 0.12) return std::nullopt;
    return 1;
  };
  const LevelCrossing u = find_level_crossing("x", 2, kGrid, on_grid(gone), gone, {}, 1e-4);
  EXPECT_EQ(u.status, "undefined");
  EXPECT_DOUBLE_EQ(u.grid_hi_s, 0.15);  // the first grid delay without a Level
}

TEST(StudyCrossing, HqrLevelsAreCooperHarperBoundaries) {
  EXPECT_EQ(hqr_level(3.5), 1);
  EXPECT_EQ(hqr_level(3.51), 2);
  EXPECT_EQ(hqr_level(6.5), 2);
  EXPECT_EQ(hqr_level(6.51), 3);
}

TEST(StudyOptions, BadInputIsRefusedNamingTheOption) {
  StudyOptions o;
  o.source.aircraft = "utility-uav";
  o.runs = 0;
  try {
    run_study(o);
    FAIL() << "accepted 0 runs";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--runs");
  }
  o.runs = 1;
  o.delays_s = {0.1, 0.05};
  try {
    run_study(o);
    FAIL() << "accepted decreasing delays";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--delays");
  }
  EXPECT_THROW(study_compensator_spec("smith"), InputError);
  EXPECT_EQ(study_compensator_spec("kalman"), "kalman:measure=theta");
  EXPECT_EQ(study_compensator_spec("predictor:delay=0.1"), "predictor:delay=0.1");
  const std::vector<double> d = flight_test_delays_s();
  ASSERT_EQ(d.size(), 7u);
  EXPECT_NEAR(d[1], 1.0 / 30.0, 1e-15);  // one 30 Hz frame
  EXPECT_NEAR(d.back(), 0.2, 1e-15);
}

}  // namespace
}  // namespace reckon::studies
