// The progress bar's estimate of the time left: proportional to the work
// left at the rate so far; nothing before any work is done.
#include <gtest/gtest.h>

#include "common/progress.h"

namespace reckon {
namespace {

TEST(Progress, EtaIsTheRemainingWorkAtTheRateSoFar) {
  EXPECT_EQ(ProgressBar::eta_text(10.0, 25, 100), "ETA 30 s");       // 10 s per 25: 75 left -> 30 s
  EXPECT_EQ(ProgressBar::eta_text(30.0, 10, 40), "ETA 1 min 30 s");  // 90 s
  EXPECT_EQ(ProgressBar::eta_text(5.0, 0, 40), "");                  // no rate yet
  EXPECT_EQ(ProgressBar::eta_text(5.0, 40, 40), "ETA 0 s");
}

TEST(Progress, QuietOrNotATerminalDrawsNothing) {
  // ctest's stderr is a pipe, not a terminal: the bar stays off either way.
  EXPECT_FALSE(ProgressBar("runs", true).shown());
  EXPECT_FALSE(ProgressBar("runs", false).shown());
}

}  // namespace
}  // namespace reckon
