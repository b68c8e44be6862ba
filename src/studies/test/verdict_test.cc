// The one verdict rule of `reckon reproduce all` (studies/verdict.h) on hand
// cases whose answers follow from the rule: ours rounded half away from zero
// to the printed decimals, then 0 units off -> reproduced, 1 -> within
// rounding, more -> not reproduced.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "studies/verdict.h"

namespace reckon::studies {
namespace {

TEST(Verdict, RoundsOursToThePrintedDecimals) {
  EXPECT_EQ(printed_verdict(0.235, "0.24"), Verdict::reproduced);        // 0.235 -> 0.24
  EXPECT_EQ(printed_verdict(0.235, "0.23"), Verdict::within_rounding);   // 0.24 vs 0.23: one unit
  EXPECT_EQ(printed_verdict(0.235, "0.22"), Verdict::not_reproduced);    // two units
  EXPECT_EQ(printed_verdict(-0.235, "-0.24"), Verdict::reproduced);      // half away from zero
  EXPECT_EQ(printed_verdict(1.27627, "1.276"), Verdict::reproduced);     // Table A.1 T_theta2
  EXPECT_EQ(printed_verdict(2499.999999999999, "2500.0"), Verdict::reproduced);
  // A decimal tie that binary stores just below it (Table F.6, RP 133 ms mean) rounds up as printed.
  EXPECT_EQ(printed_verdict(2.1260499999999998, "2.1261"), Verdict::reproduced);
  EXPECT_EQ(printed_verdict(2.1260499999999998, "2.1260"), Verdict::within_rounding);
  EXPECT_EQ(printed_verdict(2.12604, "2.1260"), Verdict::reproduced);  // not a tie
}

TEST(Verdict, ThePrecisionIsTheTextsNotTheValues) {
  // The same value printed with different precision grades differently.
  EXPECT_EQ(printed_verdict(5.3, "5"), Verdict::reproduced);
  EXPECT_EQ(printed_verdict(5.3, "5.0"), Verdict::not_reproduced);   // 5.3 vs 5.0: three units of 0.1
  EXPECT_EQ(printed_verdict(5.6, "5"), Verdict::within_rounding);    // 6 vs 5
  EXPECT_EQ(printed_verdict(6.6, "5"), Verdict::not_reproduced);     // 7 vs 5
  EXPECT_EQ(printed_verdict(0.61038, "0.6103"), Verdict::within_rounding);  // 0.6104 vs 0.6103 (Table A.2, 86 KIAS)
  EXPECT_EQ(printed_verdict(0.61038, "0.610"), Verdict::reproduced);
}

TEST(Verdict, TiesAreRecognised) {
  EXPECT_TRUE(printed_tie(0.235, "0.23"));
  EXPECT_TRUE(printed_tie(0.235, "0.24"));
  EXPECT_TRUE(printed_tie(2.24375, "2.2437"));  // Table F.13 RP 100 ms: printed rounded down
  EXPECT_FALSE(printed_tie(0.2351, "0.23"));
  EXPECT_FALSE(printed_tie(0.235, "0.22"));  // one and a half units
}

TEST(Verdict, ADocumentedRoundingIssueIsWithinRounding) {
  EXPECT_EQ(printed_verdict(0.61038, "0.6101"), Verdict::not_reproduced);
  EXPECT_EQ(printed_verdict(0.61038, "0.6101", true), Verdict::within_rounding);
  EXPECT_EQ(printed_verdict(0.61038, "0.6104", true), Verdict::reproduced);  // the flag never downgrades
}

TEST(Verdict, NoNumberIsNotReproducedAndBadTextIsRefused) {
  EXPECT_EQ(printed_verdict(std::nullopt, "3.5"), Verdict::not_reproduced);
  EXPECT_EQ(printed_verdict(std::numeric_limits<double>::quiet_NaN(), "3.5"), Verdict::not_reproduced);
  try {
    printed_verdict(1.0, "1.0x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "published");
  }
  EXPECT_STREQ(to_string(Verdict::within_rounding), "within_rounding");
}

}  // namespace
}  // namespace reckon::studies
