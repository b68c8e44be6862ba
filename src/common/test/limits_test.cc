// common/limits.h: ranges refuse what lies outside them, non-finite values
// and an open bound's endpoint, and say the range in the error.
#include "common/limits.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace reckon {
namespace {

TEST(Limits, DelayRangeIsClosed) {
  EXPECT_EQ(check_range("--delay", 0.0, limits::delay_s), 0.0);
  EXPECT_EQ(check_range("--delay", 10.0, limits::delay_s), 10.0);
  EXPECT_THROW(check_range("--delay", 10.000001, limits::delay_s), InputError);
  EXPECT_THROW(check_range("--delay", -1e-12, limits::delay_s), InputError);
  EXPECT_THROW(check_range("--delay", NAN, limits::delay_s), InputError);
  EXPECT_THROW(check_range("--delay", INFINITY, limits::delay_s), InputError);
}

TEST(Limits, AnOpenBoundRefusesItsEndpoint) {
  EXPECT_THROW(check_range("--rate", 0.0, limits::rate_hz), InputError);
  EXPECT_EQ(check_range("--rate", 1e-3, limits::rate_hz), 1e-3);
}

TEST(Limits, TheErrorNamesFieldValueAndRange) {
  try {
    check_range("duration_s", 1e12, limits::duration_s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "duration_s");
    EXPECT_EQ(e.value(), "1e+12");
    EXPECT_EQ(e.why(), "must be in (0, 3600] s (one pass or run (an hour at most))");
  }
  EXPECT_EQ(range_violation(5, limits::runs), "");
  EXPECT_THROW(check_count("runs", 50000000, limits::runs), InputError);
  EXPECT_THROW(check_count("runs", 0, limits::runs), InputError);
  EXPECT_EQ(check_count("runs", 1000000, limits::runs), 1000000);
}

}  // namespace
}  // namespace reckon
