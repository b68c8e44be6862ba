// Identification points of a session (issue 18 item 2): read with the
// input's checked keys, planned first in their objective without touching
// the random streams, counted once complete though never rated.
#include <gtest/gtest.h>

#include <numbers>

#include "common/error.h"
#include "conduct/progress.h"
#include "conduct/schedule.h"
#include "conduct/session_file.h"

namespace reckon::conduct {
namespace {

const std::string kBase = R"(
[session]
seed = 5
[[pilot]]
number = 1
[[pilot]]
number = 2
[[objective]]
number = 1
task = "random"
warmup_ms = 33.33
  [[objective.matrix]]
  mop = 2
  delays_ms = [33.33, 100, 166.67]
)";

const std::string kIdentification = R"(
  [[objective.identification]]
  kind = "3211"
  amplitude_deg = -1.5
  pulse_s = 0.25
  pilots = [2]
)";

std::string refused_field(const std::string& text) {
  try {
    parse_session(text);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(IdentificationPoint, FirstInTheObjectiveAndTheRestPlannedAsWithoutIt) {
  const SessionSpec plain = parse_session(kBase), with = parse_session(kBase + kIdentification);
  ASSERT_EQ(with.objectives[0].identification.size(), 1u);
  const IdentificationSpec& is = with.objectives[0].identification[0];
  EXPECT_EQ(is.input.shape, sim::InputShape::three_two_one_one);
  EXPECT_DOUBLE_EQ(is.input.amplitude, -1.5 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(is.input.start_s, 1.0);
  const auto a = plan_session(plain), b = plan_session(with);
  // RP1 is not listed: the same schedule. RP2: the input first, then the same points.
  ASSERT_EQ(b[0].items.size(), a[0].items.size());
  ASSERT_EQ(b[1].items.size(), a[1].items.size() + 1);
  const PlannedPoint& id = b[1].items[0].point;
  EXPECT_EQ(id.point.kind, record::PointKind::identification);
  EXPECT_EQ(id.point.label, "W1-RP2-id1");
  EXPECT_EQ(id.point.compensation, "none");
  ASSERT_TRUE(id.input);
  EXPECT_EQ(id.input->pulse_width_s, 0.25);
  for (std::size_t i = 0; i < a[1].items.size(); ++i) {
    const record::TestPoint &x = a[1].items[i].point.point, &y = b[1].items[i + 1].point.point;
    EXPECT_EQ(x.effective_label(), y.effective_label()) << i;
    EXPECT_EQ(x.task, y.task) << i;  // no draw taken from the task stream
    EXPECT_EQ(x.added_delay_s, y.added_delay_s) << i;
  }
  // Progress: a complete unrated pass of the input counts; of the warm-up it does not.
  std::vector<RecordedPass> passes{{"W1-RP2-id1", 2, record::PassStatus::complete, std::nullopt, std::nullopt}};
  auto n = next_pass(with, b[1], passes);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->point.point.kind, record::PointKind::warmup);
  passes.push_back({n->point.point.effective_label(), 2, record::PassStatus::complete, std::nullopt, std::nullopt});
  n = next_pass(with, b[1], passes);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->point.point.kind, record::PointKind::warmup);
  EXPECT_EQ(n->attempt, 2);
}

TEST(IdentificationPoint, BadKeysNameTheFieldAndAnInputAloneIsAnObjective) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kBase + kIdentification;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string f = "objective[1].identification[1].";
  EXPECT_EQ(refused_field(with("amplitude_deg = -1.5", "amplitude_deg = 0")), f + "amplitude_deg");
  EXPECT_EQ(refused_field(with("amplitude_deg = -1.5", "amplitude_deg = -40")), f + "amplitude_deg");
  EXPECT_EQ(refused_field(with("amplitude_deg = -1.5", "")), f + "amplitude_deg");
  EXPECT_EQ(refused_field(with("pulse_s = 0.25", "pulse_s = 0")), f + "pulse_s");
  EXPECT_EQ(refused_field(with("kind = \"3211\"", "kind = \"triplet\"")), f + "kind");
  EXPECT_EQ(refused_field(with("pilots = [2]", "pilots = [3]")), f + "pilots");
  EXPECT_EQ(refused_field(with("pilots = [2]", "delay_ms = -5")), f + "delay_ms");
  EXPECT_EQ(refused_field(with("pilots = [2]", "width_s = 1")), f + "width_s");
  const std::string alone = "[[pilot]]\nnumber = 1\n[[objective]]\nnumber = 1\n" + kIdentification.substr(0, kIdentification.find("  pilots"));
  EXPECT_EQ(refused_field(alone), "(accepted)");
}

}  // namespace
}  // namespace reckon::conduct
