// Row selection and level pairing for the Appendix F comparisons.
#include "stats/selection.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace reckon::stats {
namespace {

Table ratings() {
  Table t;
  t.source = "ratings.csv";
  t.columns = {"rp", "tau_d_ms", "kind", "pior"};
  t.rows = {{"1", "100", "matrix", "2"}, {"4", "100.0", "matrix", "3"}, {"2", "200", "warmup", ""},
            {"5", "200", "matrix", "4"}, {"3", "300", "matrix", "5"},   {"6", "400", "reset", "1"}};
  return t;
}

TEST(Selection, WithoutRowsLeavesOutEveryListedValueOfTheColumn) {
  const Table t = without_rows(ratings(), "kind=warmup,reset");
  ASSERT_EQ(t.rows.size(), 4u);
  for (const auto& r : t.rows) EXPECT_EQ(r[2], "matrix");
  EXPECT_EQ(without_rows(ratings(), "kind=none").rows.size(), 6u);
  EXPECT_THROW(without_rows(ratings(), "=warmup"), InputError);
  EXPECT_THROW(without_rows(ratings(), "kind"), InputError);
  EXPECT_THROW(without_rows(ratings(), "colour=red"), InputError);  // no such column
}

TEST(Selection, FillTurnsOnlyEmptyCellsIntoTheNumber) {
  Table t = ratings();
  fill_empty_cells(t, "pior", 5);
  EXPECT_EQ(t.rows[2][3], "5");
  EXPECT_EQ(t.rows[0][3], "2");
  EXPECT_EQ(t.rows[4][3], "5");
}

TEST(Selection, PilotsAgainstEngineersArePairedAtEachDelayNumerically) {
  // RP 1-3 are Pilot, 4-6 FTE (thesis Appendix D); "100" and "100.0" are one level.
  const Comparison c = compare_within(ratings(), "pior", {"tau_d_ms"}, "rp", "tau_d_ms");
  EXPECT_EQ(c.label_a, "Pilot");
  EXPECT_EQ(c.label_b, "FTE");
  // Pilot has 100, 200 (empty: missing), 300; FTE 100.0, 200, 400: two common levels.
  ASSERT_EQ(c.levels.size(), 2u);
  EXPECT_EQ(c.levels[0].a.key.at("tau_d_ms"), "100");
  EXPECT_EQ(c.levels[0].b.key.at("tau_d_ms"), "100.0");
  EXPECT_EQ(c.levels[0].a.values, std::vector<double>{2});
  EXPECT_EQ(c.levels[0].b.values, std::vector<double>{3});
  EXPECT_EQ(c.levels[1].a.values.size(), 0u);
  EXPECT_EQ(c.levels[1].a.missing, 1u);
  EXPECT_EQ(c.levels[1].b.values, std::vector<double>{4});
}

TEST(Selection, AColumnComparisonTakesTheTwoNamedValues) {
  // No --by: one level holding every row of each side.
  const Comparison c = compare_within(ratings(), "pior", {}, "kind=matrix,reset", "");
  EXPECT_EQ(c.label_a, "kind=matrix");
  EXPECT_EQ(c.label_b, "kind=reset");
  ASSERT_EQ(c.levels.size(), 1u);
  EXPECT_EQ(c.levels[0].a.values, (std::vector<double>{2, 3, 4, 5}));
  EXPECT_EQ(c.levels[0].b.values, std::vector<double>{1});
  // By delay: reset has only 400 ms, matrix no 400 ms, so no level is shared.
  EXPECT_THROW((void)compare_within(ratings(), "pior", {"tau_d_ms"}, "kind=matrix,reset", "tau_d_ms"), InputError);
}

TEST(Selection, ABadComparisonIsRefusedNamingTheOption) {
  for (const std::string spec : {"", "kind", "kind=matrix", "kind=a,b,c"}) {
    try {
      (void)compare_within(ratings(), "pior", {"tau_d_ms"}, spec, "tau_d_ms");
      FAIL() << spec;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("compare"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace reckon::stats
