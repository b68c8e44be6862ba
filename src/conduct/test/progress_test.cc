// Where a session stands, from its recorded passes: a pass counts once it
// is complete and rated; an interrupted one is flown again with its seed.
#include <gtest/gtest.h>

#include "conduct/progress.h"

namespace reckon::conduct {
namespace {

SessionSpec session() { return read_session_file(std::string(RECKON_EXAMPLES_DIR) + "/objective1.toml"); }

RecordedPass rated(const NextPass& n, int pilot, int pio) {
  return {n.point.point.effective_label(), pilot, record::PassStatus::complete, pio, 4};
}

TEST(Progress, WalksTheScheduleAndTheBuildUpByTheRatings) {
  const SessionSpec s = session();
  const auto scheds = plan_session(s);
  const PilotSchedule& rp2 = scheds[1];
  std::vector<RecordedPass> passes;
  // Warm-up, worst case.
  for (int i = 0; i < 2; ++i) {
    const auto n = next_pass(s, rp2, passes);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->item, i);
    passes.push_back(rated(*n, 2, 2));
  }
  // The build-up: 33, 67, 100, 133, 167 ms; PIOR 5 at the fifth step ends it.
  const int pior[] = {2, 3, 3, 4, 5};
  for (int step = 1; step <= 5; ++step) {
    const auto n = next_pass(s, rp2, passes);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->buildup_step, step);
    EXPECT_EQ(n->point.point.number, 1120 + step);  // W1 X1 Y2 Z=step
    EXPECT_NEAR(n->point.point.added_delay_s * 1e3, 33.33 * step, 1e-9);
    passes.push_back(rated(*n, 2, pior[step - 1]));
  }
  const auto bu = build_ups(s, scheds, passes);
  ASSERT_EQ(bu.size(), 6u);
  EXPECT_EQ(bu[1].pilot, 2);
  ASSERT_TRUE(bu[1].state.tau_d_max_ms);
  EXPECT_NEAR(*bu[1].state.tau_d_max_ms, 166.65, 1e-9);
  EXPECT_FALSE(bu[0].state.finished);  // RP1 has not flown
  // Then the matrix, in the planned order.
  const auto n = next_pass(s, rp2, passes);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->item, 3);
  EXPECT_EQ(n->point.point.label, rp2.items[3].point.point.effective_label());
}

TEST(Progress, AnInterruptedPassIsFlownAgainWithItsSeed) {
  const SessionSpec s = session();
  const auto scheds = plan_session(s);
  const PilotSchedule& rp1 = scheds[0];
  std::vector<RecordedPass> passes;
  const auto first = next_pass(s, rp1, passes);
  ASSERT_TRUE(first);
  const auto seed = pass_seed(s.seed, 1, first->point.point.effective_label(), first->pass_index);
  // Killed mid-pass (resume marks it incomplete), then voided by the conductor, then unrated.
  for (auto status : {record::PassStatus::incomplete, record::PassStatus::voided}) {
    passes.push_back({first->point.point.effective_label(), 1, status, std::nullopt, std::nullopt});
    const auto again = next_pass(s, rp1, passes);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->point.point.effective_label(), first->point.point.effective_label());
    EXPECT_EQ(again->pass_index, 1);
    EXPECT_EQ(again->attempt, static_cast<int>(passes.size()) + 1);
    EXPECT_EQ(pass_seed(s.seed, 1, again->point.point.effective_label(), again->pass_index), seed);
  }
  passes.push_back({first->point.point.effective_label(), 1, record::PassStatus::complete, std::nullopt, std::nullopt});
  EXPECT_EQ(next_pass(s, rp1, passes)->item, 0) << "a complete pass without a rating does not count";
  passes.push_back(rated(*first, 1, 2));
  EXPECT_EQ(next_pass(s, rp1, passes)->item, 1);
  // Other pilots' passes do not move RP1.
  EXPECT_EQ(next_pass(s, scheds[2], passes)->item, 0);
  // Distinct passes get distinct seeds.
  EXPECT_NE(pass_seed(s.seed, 1, "1211", 1), pass_seed(s.seed, 1, "1211", 2));
  EXPECT_NE(pass_seed(s.seed, 1, "1211", 1), pass_seed(s.seed, 2, "1211", 1));
  EXPECT_NE(pass_seed(s.seed, 1, "1211", 1), pass_seed(s.seed, 1, "1212", 1));
}

TEST(Progress, ASessionEnds) {
  const SessionSpec s = read_session_file(std::string(RECKON_EXAMPLES_DIR) + "/quick.toml");
  const auto scheds = plan_session(s);
  ASSERT_EQ(scheds.size(), 1u);
  ASSERT_EQ(scheds[0].items.size(), 2u);
  std::vector<RecordedPass> passes;
  while (auto n = next_pass(s, scheds[0], passes)) passes.push_back(rated(*n, 1, 3));
  EXPECT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].point_label, "1211");
  EXPECT_EQ(passes[1].point_label, "2211");
}

}  // namespace
}  // namespace reckon::conduct
