// The planner: reproducible from the seed, warm-up then worst case first,
// resets where the delay jumps (and at random), WXYZ numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "conduct/schedule.h"
#include "conduct/session_file.h"

namespace reckon::conduct {
namespace {

SessionSpec objective1(std::uint64_t seed, double random_p) {
  SessionSpec s = read_session_file(std::string(RECKON_EXAMPLES_DIR) + "/objective1.toml");
  s.seed = seed;
  s.objectives[0].random_reset_probability = random_p;
  return s;
}

std::vector<std::string> labels(const PilotSchedule& p) {
  std::vector<std::string> out;
  for (const auto& it : p.items) out.push_back(it.kind == ScheduleItem::Kind::buildup ? "buildup" : it.point.point.effective_label());
  return out;
}

TEST(Schedule, ReproducibleFromItsSeedAndDifferentForAnother) {
  const auto a = plan_session(objective1(7, 0.2));
  const auto b = plan_session(objective1(7, 0.2));
  const auto c = plan_session(objective1(8, 0.2));
  ASSERT_EQ(a.size(), 6u);
  int differ = 0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    EXPECT_EQ(labels(a[p]), labels(b[p]));
    for (std::size_t i = 0; i < a[p].items.size(); ++i)
      EXPECT_EQ(a[p].items[i].point.point.added_delay_s, b[p].items[i].point.point.added_delay_s);
    differ += labels(a[p]) != labels(c[p]) ? 1 : 0;
  }
  EXPECT_GE(differ, 4);  // 6! orders: two seeds agree for a pilot with probability ~1/720
}

TEST(Schedule, WarmupWorstCaseBuildUpThenTheMatrixWithResetsAtEveryJump) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    for (const PilotSchedule& p : plan_session(objective1(seed, 0.0))) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " RP" + std::to_string(p.pilot));
      ASSERT_GE(p.items.size(), 9u);
      EXPECT_EQ(p.items[0].point.point.kind, record::PointKind::warmup);
      EXPECT_NEAR(p.items[0].point.point.added_delay_s, 0.03333, 1e-9);
      EXPECT_EQ(p.items[1].point.point.kind, record::PointKind::worst_case);
      EXPECT_NEAR(p.items[1].point.point.added_delay_s, 0.200, 1e-9);
      EXPECT_EQ(p.items[2].kind, ScheduleItem::Kind::buildup);
      // The matrix: Table D.2's six delays, each once, numbered 1 2 Y Z in order.
      std::multiset<double> delays;
      int z = 0;
      double previous = -1;  // after a build-up the last delay is unknown: no rule for the first point
      bool reset_pending = false;
      for (std::size_t i = 3; i < p.items.size(); ++i) {
        const record::TestPoint& tp = p.items[i].point.point;
        EXPECT_EQ(tp.pilot_number, p.pilot);
        EXPECT_EQ(p.items[i].order, static_cast<int>(i + 1));
        if (tp.kind == record::PointKind::reset) {
          EXPECT_NEAR(tp.added_delay_s, 0.03333, 1e-9);  // the best case
          EXPECT_EQ(tp.number, 0);
          EXPECT_FALSE(reset_pending) << "two resets in a row";
          reset_pending = true;
          continue;
        }
        ASSERT_EQ(tp.kind, record::PointKind::matrix);
        ++z;
        EXPECT_EQ(tp.number, 1000 + 200 + p.pilot * 10 + z);
        EXPECT_EQ(tp.label, std::to_string(tp.number));
        const double ms = tp.added_delay_s * 1e3;
        // A reset exactly where the delay jumps by more than 70 ms, and nowhere else (p = 0).
        const bool jump = previous >= 0 && std::abs(ms - previous) > 70;
        EXPECT_EQ(reset_pending, jump) << "point " << tp.number << " from " << previous << " to " << ms << " ms";
        reset_pending = false;
        previous = ms;
        delays.insert(std::round(ms * 100) / 100);
      }
      EXPECT_EQ(z, 6);
      EXPECT_EQ(delays, (std::multiset<double>{33.33, 66.67, 100, 133.33, 166.67, 200}));
    }
  }
}

TEST(Schedule, RandomResetsFallInGapsAtTheirProbability) {
  // Gaps with no jump get a reset with probability 0.2: over 200 seeds x 6
  // pilots (about 3000 such gaps) the share is 0.2 +/- 0.03 (4 sigma).
  int gaps = 0, resets = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed)
    for (const PilotSchedule& p : plan_session(objective1(seed, 0.2))) {
      double previous = -1;
      bool pending = false;
      for (std::size_t i = 3; i < p.items.size(); ++i) {
        const record::TestPoint& tp = p.items[i].point.point;
        if (tp.kind == record::PointKind::reset) {
          pending = true;
          continue;
        }
        const double ms = tp.added_delay_s * 1e3;
        if (previous >= 0 && std::abs(ms - previous) <= 70) {
          ++gaps;
          resets += pending ? 1 : 0;
        }
        pending = false;
        previous = ms;
      }
    }
  ASSERT_GT(gaps, 2000);
  EXPECT_NEAR(static_cast<double>(resets) / gaps, 0.2, 0.03);
}

TEST(Schedule, ResetLabelsAreUniqueAndTasksDrawnFromTheFour) {
  std::set<record::Task> tasks;
  for (const PilotSchedule& p : plan_session(objective1(3, 0.5))) {
    std::set<std::string> seen;
    for (const auto& l : labels(p)) EXPECT_TRUE(seen.insert(l).second) << l;
    for (const auto& it : p.items)
      if (it.kind == ScheduleItem::Kind::point) tasks.insert(it.point.point.task);
  }
  EXPECT_EQ(tasks.size(), 4u);  // task = "random": all four halves occur over ~60 points
}

TEST(Schedule, TableD4AndD5PointsGoToTheirPilots) {
  const SessionSpec s = read_session_file(std::string(RECKON_EXAMPLES_DIR) + "/objective3.toml");
  for (const PilotSchedule& p : plan_session(s)) {
    int d4 = 0, d5 = 0;
    for (const auto& it : p.items) {
      const record::TestPoint& tp = it.point.point;
      if (tp.kind != record::PointKind::matrix) continue;
      EXPECT_NEAR(tp.added_delay_s, 0.1, 1e-12);
      if (tp.number / 100 % 10 == 1) {
        ++d4;
        EXPECT_EQ(it.point.perturbation.size(), 3u);
        EXPECT_NE(tp.perturbation_json.find("Cm_q"), std::string::npos);
      } else {
        ++d5;
        ASSERT_TRUE(tp.compensated_delay_s);
        EXPECT_TRUE(std::abs(*tp.compensated_delay_s - 0.067) < 1e-12 || std::abs(*tp.compensated_delay_s - 0.133) < 1e-12);
        const bool spec_says = tp.compensation.find("delay=0.067,") != std::string::npos ||
                               tp.compensation.find("delay=0.133,") != std::string::npos;
        EXPECT_TRUE(spec_says) << tp.compensation;
      }
    }
    EXPECT_EQ(d4, 4);
    EXPECT_EQ(d5, 2);
  }
}

}  // namespace
}  // namespace reckon::conduct
