// common/number.h: the one number parser, and RECKON_DEMAND's abort.
#include "common/number.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace reckon {
namespace {

TEST(Number, AcceptsWholeFiniteNumbers) {
  EXPECT_EQ(to_finite_number("2.5"), 2.5);
  EXPECT_EQ(to_finite_number(" -1e-3 "), -1e-3);
  EXPECT_EQ(to_finite_number("0"), 0.0);
}

TEST(Number, RefusesWhatIsNotAFiniteNumber) {
  for (const char* bad : {"", " ", "3x", "nan", "inf", "-Inf", "1e999", "-1e999", "1,2", "0.1.2"})
    EXPECT_FALSE(to_finite_number(bad).has_value()) << bad;
}

TEST(Number, ParseNamesTheFieldAndTheText) {
  try {
    parse_number("--delay", "abc");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--delay");
    EXPECT_EQ(e.value(), "'abc'");
  }
}

TEST(Number, ListSplitsAndNamesTheBadItem) {
  EXPECT_EQ(parse_number_list("--w", "1,2.5,3"), (std::vector<double>{1, 2.5, 3}));
  EXPECT_EQ(parse_number_list("r", "1/20/30", '/'), (std::vector<double>{1, 20, 30}));
  try {
    parse_number_list("--w", "1,,3");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--w");
    EXPECT_NE(std::string(e.what()).find("item 2"), std::string::npos) << e.what();
  }
}

TEST(DemandDeathTest, AbortsWithTheConditionAndMessage) {
  EXPECT_DEATH(RECKON_DEMAND(1 + 1 == 3, "arithmetic"), "internal error.*1 \\+ 1 == 3.*arithmetic");
}

}  // namespace
}  // namespace reckon
