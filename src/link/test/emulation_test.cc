// Delay profiles and the in-process link emulator, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/error.h"
#include "link/delay_profile.h"
#include "link/link_emulator.h"

using namespace reckon::link;
using reckon::InputError;

TEST(DelayProfile, PointsClosedFormsJumpsAndCursor) {
  // An experiment file's delay_points_s: piecewise linear, a repeated time a jump.
  const DelayProfile ramp = DelayProfile::points({{0.0, 0.1}, {45.0, 0.4}}, "link.delay");
  EXPECT_DOUBLE_EQ(ramp.at(-1), 0.1);
  EXPECT_DOUBLE_EQ(ramp.at(22.5), 0.25);
  EXPECT_DOUBLE_EQ(ramp.at(50), 0.4);
  EXPECT_NEAR(ramp.mean_s(0, 45), 0.25, 1e-15);
  EXPECT_NEAR(ramp.mean_s(0, 90), (0.25 * 45 + 0.4 * 45) / 90, 1e-15);
  // A jump at 10 s: 100 ms before, 400 ms from then on.
  const DelayProfile jump = DelayProfile::points({{0.0, 0.1}, {10.0, 0.1}, {10.0, 0.4}}, "link.delay");
  EXPECT_DOUBLE_EQ(jump.at(9.999), 0.1);
  EXPECT_DOUBLE_EQ(jump.at(10.0), 0.4);
  EXPECT_NEAR(jump.mean_s(0, 20), 0.25, 1e-12);
  // The same points in text form.
  EXPECT_EQ(DelayProfile::parse("--delay", "points:0=0.1,10=0.1,10=0.4").describe(), "points:0=0.1,10=0.1,10=0.4");
  DelayProfile::Cursor cur(jump, 30.0), cur2(ramp, 30.0);
  for (int k = 0; k <= 3000; ++k) {
    const double t = k / 130.0;
    ASSERT_EQ(cur.at(t), jump.at(t)) << t;
    ASSERT_EQ(cur2.at(t), ramp.at(t)) << t;
  }
  cur.reset();
  EXPECT_EQ(cur.at(0.0), 0.1);
  try {
    DelayProfile::points({{1.0, 0.1}, {0.5, 0.2}}, "link.delay");
    ADD_FAILURE() << "decreasing times accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "link.delay t_s");
    EXPECT_EQ(e.value(), "0.5");
  }
  EXPECT_THROW(DelayProfile::points({{0.0, -0.1}}), InputError);
  EXPECT_THROW(DelayProfile::points({}), InputError);
}

TEST(DelayProfile, MeanOfEveryShapeIsItsTimeAverage) {
  // Closed forms over [0, 30]: ramp 0.1 -> 0.4 over 30 s averages 0.25;
  // a 0.1/0.7 square of period 4 s over 28 s (7 periods) averages 0.4;
  // steps 0.25 (0-10), 0.6 (10-20), 0.25 (20-30) average 1.1/3.
  EXPECT_NEAR(DelayProfile::parse("d", "ramp:0.1:0.4:30").mean_s(0, 30), 0.25, 1e-12);
  EXPECT_NEAR(DelayProfile::parse("d", "square:0.1:0.7:4").mean_s(0, 28), 0.4, 1e-12);
  EXPECT_NEAR(DelayProfile::parse("d", "steps:0=0.25,10=0.6,20=0.25").mean_s(0, 30), 1.1 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(DelayProfile::fixed(0.2).mean_s(5, 5), 0.2);
  // The cursor over a ramp tabulated to its end reads the ramp (to round-off).
  const DelayProfile r = DelayProfile::ramp(0.1, 0.4, 30);
  DelayProfile::Cursor c(r, 45.0);
  for (double t = 0; t < 45; t += 0.37) ASSERT_NEAR(c.at(t), r.at(t), 1e-15) << t;
}

TEST(DelayProfile, ShapesAndParsing) {
  EXPECT_DOUBLE_EQ(DelayProfile::parse("--delay", "0.25").at(7.0), 0.25);
  const auto ramp = DelayProfile::parse("--delay", "ramp:0.1:0.4:30");
  EXPECT_DOUBLE_EQ(ramp.at(-1.0), 0.1);
  EXPECT_DOUBLE_EQ(ramp.at(15.0), 0.25);
  EXPECT_DOUBLE_EQ(ramp.at(30.0), 0.4);
  EXPECT_DOUBLE_EQ(ramp.at(99.0), 0.4);
  const auto steps = DelayProfile::parse("--delay", "steps:0=0.25,10=0.6,20=0.25");
  EXPECT_DOUBLE_EQ(steps.at(9.999), 0.25);
  EXPECT_DOUBLE_EQ(steps.at(10.0), 0.6);
  EXPECT_DOUBLE_EQ(steps.at(25.0), 0.25);
  EXPECT_DOUBLE_EQ(steps.max_s(), 0.6);
  const auto sq = DelayProfile::parse("--delay", "square:0.1:0.7:4");
  EXPECT_DOUBLE_EQ(sq.at(1.0), 0.1);
  EXPECT_DOUBLE_EQ(sq.at(3.0), 0.7);
  EXPECT_DOUBLE_EQ(sq.at(5.0), 0.1);
  EXPECT_EQ(steps.describe(), "steps:0=0.25,10=0.6,20=0.25");
}

// Piecewise-linear reading of breakpoints (a jump: the later point holds).
double read_breakpoints(const std::vector<std::pair<double, double>>& p, double t) {
  if (t < p.front().first) return p.front().second;
  std::size_t i = 0;
  while (i < p.size() && p[i].first <= t) ++i;
  if (i == p.size()) return p.back().second;
  const auto& a = p[i - 1];
  const auto& b = p[i];
  return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
}

TEST(DelayProfile, BreakpointsReproduceTheProfileExactly) {
  for (const char* text : {"0.25", "ramp:0.1:0.4:45", "steps:0=0.25,10=0.6,20=0.25", "square:0.1:0.4:15", "square:0.1:0.7:4"}) {
    const auto p = DelayProfile::parse("--delay", text);
    const auto b = p.breakpoints(45.0);
    for (int k = 0; k <= 45 * 130; ++k) {
      const double t = k / 130.0;
      ASSERT_NEAR(read_breakpoints(b, t), p.at(t), 1e-15) << text << " at " << t;
    }
    // The jumps themselves: either side of each square-wave edge.
    if (std::string(text) == "square:0.1:0.4:15") {
      ASSERT_EQ(read_breakpoints(b, 7.5 - 1e-9), 0.1) << text;
      ASSERT_EQ(read_breakpoints(b, 7.5), 0.4) << text;
      ASSERT_EQ(read_breakpoints(b, 15.0 - 1e-9), 0.4) << text;
      ASSERT_EQ(read_breakpoints(b, 15.0), 0.1) << text;
    }
  }
  EXPECT_THROW(DelayProfile::fixed(0.1).breakpoints(0.0), InputError);
}

TEST(DelayProfile, BadTextNamesTheField) {
  for (const char* bad : {"-0.1", "abc", "ramp:0.1:0.4", "ramp:0.1:0.4:0", "steps:5=0.1,1=0.2", "steps:",
                          "warp:1", "nan", "square:0.1:x:1"}) {
    try {
      DelayProfile::parse("--delay", bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--delay") << bad;
    }
  }
}

TEST(Emulator, FixedDelayIsExact) {
  EmulationConfig cfg;
  cfg.delay = DelayProfile::fixed(0.2);
  LinkEmulator<int> link(cfg);
  for (int i = 0; i < 10; ++i) link.push(i, 0.01 * i);
  int v = -1;
  EXPECT_FALSE(link.pop(0.1999, v));
  for (int i = 0; i < 10; ++i) {
    ASSERT_FALSE(link.pop(0.2 + 0.01 * i - 1e-9, v)) << i;
    ASSERT_TRUE(link.pop(0.2 + 0.01 * i, v));
    EXPECT_EQ(v, i);
  }
}

TEST(Emulator, FrameQuantisedDelayLandsOnFrameBoundaries) {
  // 60 Hz frames: an item sent at 0.001 s with 0.1 s delay is due at 0.101,
  // delivered at the next boundary 7/60 = 0.11667 s.
  EmulationConfig cfg;
  cfg.delay = DelayProfile::fixed(0.1);
  cfg.quantum_s = 1.0 / 60.0;
  LinkEmulator<int> link(cfg);
  link.push(1, 0.001);
  EXPECT_NEAR(*link.next_due_s(), 7.0 / 60.0, 1e-12);
}

TEST(Emulator, RampDelayFollowsProfileAndStaysFifo) {
  // A 400 -> 100 ms ramp over 0.1 s shrinks the delay faster than time passes:
  // late items would overtake early ones; FIFO holds them back instead.
  EmulationConfig cfg;
  cfg.delay = DelayProfile::ramp(0.4, 0.1, 0.1);
  LinkEmulator<int> link(cfg);
  for (int i = 0; i <= 10; ++i) link.push(i, 0.01 * i);
  std::vector<int> order;
  int v;
  double t = 0.0;
  while (link.in_flight()) {
    t = *link.next_due_s();
    while (link.pop(t, v)) order.push_back(v);
  }
  for (int i = 0; i <= 10; ++i) EXPECT_EQ(order[i], i);
  EXPECT_EQ(link.stats().reordered, 0u);
  EXPECT_DOUBLE_EQ(t, 0.4);  // everything queued behind the first item
}

TEST(Emulator, LossAndDuplicationRatesMatchProbabilities) {
  EmulationConfig cfg;
  cfg.loss = 0.2;
  cfg.duplicate = 0.1;
  cfg.seed = 42;
  LinkEmulator<int> link(cfg);
  const int n = 20000;
  for (int i = 0; i < n; ++i) link.push(i, 1e-3 * i);
  int v;
  std::uint64_t got = 0;
  while (link.pop(1e9, v)) ++got;
  // Binomial: 4 standard deviations.
  const double sd_loss = std::sqrt(n * 0.2 * 0.8);
  EXPECT_NEAR(static_cast<double>(link.stats().lost), 0.2 * n, 4 * sd_loss);
  const double kept = n - static_cast<double>(link.stats().lost);
  EXPECT_NEAR(static_cast<double>(link.stats().duplicated), 0.1 * kept, 4 * std::sqrt(kept * 0.09));
  EXPECT_EQ(got, n - link.stats().lost + link.stats().duplicated);
}

TEST(Emulator, JitterStatisticsAndReordering) {
  EmulationConfig cfg;
  cfg.delay = DelayProfile::fixed(0.2);
  cfg.jitter_s = 0.02;
  cfg.reorder = true;
  cfg.seed = 7;
  LinkEmulator<double> link(cfg);
  const int n = 10000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double t = 0.001 * i;
    link.push(t, t);
  }
  double sent, last_due = 0;
  int count = 0;
  while (link.in_flight()) {
    last_due = *link.next_due_s();
    ASSERT_TRUE(link.pop(last_due, sent));
    const double d = last_due - sent;
    sum += d;
    sum2 += d * d;
    ++count;
  }
  const double mean = sum / count, sd = std::sqrt(sum2 / count - mean * mean);
  EXPECT_NEAR(mean, 0.2, 4 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.02, 0.001);
  // Items 1 ms apart with 20 ms jitter overtake each other often.
  EXPECT_GT(link.stats().reordered, static_cast<std::uint64_t>(n / 4));
}

TEST(Emulator, InvalidConfigurationNamesTheField) {
  EmulationConfig cfg;
  cfg.loss = 1.5;
  try {
    LinkEmulator<int> l(cfg);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "loss");
  }
  cfg.loss = 0;
  cfg.jitter_s = -1;
  EXPECT_THROW(LinkEmulator<int>{cfg}, InputError);
}
