// The build-up protocol and the thesis's tau_d,max rule.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "conduct/buildup.h"

namespace reckon::conduct {
namespace {

TEST(BuildUp, StopsAtTheFirstPassRatedAtTheLimit) {
  BuildUpSpec b;  // 33.33 ms steps from 33.33 to 400 ms, PIOR 5
  BuildUpState s = build_up_state(b, {});
  EXPECT_EQ(s.next_step, 1);
  EXPECT_FALSE(s.finished);
  s = build_up_state(b, {2, 3, 3, 4});
  EXPECT_EQ(s.next_step, 5);
  EXPECT_FALSE(s.finished);
  EXPECT_NEAR(build_up_delay_ms(b, 5), 166.65, 1e-9);
  s = build_up_state(b, {2, 3, 3, 4, 5});
  EXPECT_TRUE(s.finished);
  ASSERT_TRUE(s.tau_d_max_ms);
  EXPECT_NEAR(*s.tau_d_max_ms, 166.65, 1e-9);
  // A 6 counts as reaching 5; ratings after the limit are not looked at.
  s = build_up_state(b, {6, 1});
  EXPECT_NEAR(*s.tau_d_max_ms, 33.33, 1e-9);
  // Never reaching the limit ends at max_ms (12 steps: 33.33 ... 399.96) without a tau_d,max.
  s = build_up_state(b, std::vector<int>(12, 3));
  EXPECT_TRUE(s.finished);
  EXPECT_FALSE(s.tau_d_max_ms);
  EXPECT_FALSE(build_up_state(b, std::vector<int>(11, 3)).finished);
}

// Table F.1: the six pilots' build-up results, 166-266 ms. Three of six
// reached PIOR 5 at 200 ms or less (RP2 166, RP1 200, RP5 200): the flight
// test's baseline tau_d,max was 200 ms nominal (Section 5.1.2).
TEST(BuildUp, TheThreeOfSixRuleOnTableF1GivesTheFlightTestsTwoHundredMs) {
  std::ifstream in(std::string(RECKON_THESIS_DATA_DIR) + "/f1_max_additional_delay.csv");
  ASSERT_TRUE(in);
  std::string line;
  std::getline(in, line);
  std::vector<std::optional<double>> per_pilot;
  while (std::getline(in, line)) per_pilot.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  ASSERT_EQ(per_pilot.size(), 6u);
  const SessionTauDMax r = session_tau_d_max(per_pilot, 3);
  ASSERT_TRUE(r.tau_d_max_ms);
  EXPECT_EQ(*r.tau_d_max_ms, 200);
  EXPECT_EQ(r.pilots_reached, 6);
  // With only two pilots reaching the limit there is no tau_d,max.
  EXPECT_FALSE(session_tau_d_max({166.0, std::nullopt, 200.0, std::nullopt}, 3).tau_d_max_ms);
}

}  // namespace
}  // namespace reckon::conduct
