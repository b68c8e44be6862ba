// Session files: the shipped examples read; bad files are refused naming the field.
#include <gtest/gtest.h>

#include "common/error.h"
#include "conduct/session_file.h"

namespace reckon::conduct {
namespace {

const std::string kMinimal = R"(
[session]
seed = 5
[[pilot]]
number = 1
[[objective]]
number = 1
  [[objective.matrix]]
  mop = 2
  delays_ms = [33.33, 100]
)";

std::string refused_field(const std::string& text) {
  try {
    parse_session(text);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(SessionFile, ExamplesRead) {
  for (const char* name : {"quick.toml", "objective1.toml", "objective2.toml", "objective3.toml", "thesis.toml"}) {
    SCOPED_TRACE(name);
    const SessionSpec s = read_session_file(std::string(RECKON_EXAMPLES_DIR) + "/" + name);
    EXPECT_FALSE(s.pilots.empty());
    EXPECT_FALSE(s.objectives.empty());
  }
  const SessionSpec o1 = read_session_file(std::string(RECKON_EXAMPLES_DIR) + "/objective1.toml");
  ASSERT_EQ(o1.pilots.size(), 6u);
  EXPECT_EQ(o1.pilots[3].pilot.role, record::PilotRole::flight_test_engineer);
  EXPECT_EQ(o1.pilots[2].pilot.experience_hours, 4500);  // Table D.1
  ASSERT_TRUE(o1.objectives[0].buildup);
  EXPECT_EQ(o1.objectives[0].buildup->pior_limit, 5);
  EXPECT_EQ(o1.objectives[0].matrices[0].points.size(), 6u);
  const SessionSpec o3 = read_session_file(std::string(RECKON_EXAMPLES_DIR) + "/objective3.toml");
  // Table D.4: RP1's first row is Cm_alpha -20 %, Cm_q -20 %, Cm_delta_e +20 %.
  const MatrixPointSpec& d4 = o3.objectives[0].matrices[0].points[0];
  EXPECT_DOUBLE_EQ(d4.perturbation.at("Cm_alpha"), -0.2);
  EXPECT_DOUBLE_EQ(d4.perturbation.at("Cm_delta_e"), 0.2);
  EXPECT_EQ(d4.pilots, std::vector<int>{1});
  EXPECT_EQ(*o3.objectives[0].matrices[1].points[0].compensated_delay_ms, 67);  // Table D.5
}

TEST(SessionFile, BadFilesAreRefusedNamingTheField) {
  EXPECT_EQ(refused_field(kMinimal), "(accepted)");
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kMinimal;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(refused_field(with("mop = 2", "mop = 2\n  task = \"3C\"")), "objective[1].matrix[1].task");  // unknown key there
  EXPECT_EQ(refused_field(with("[[objective]]\nnumber = 1", "[[objective]]\nnumber = 1\ntask = \"3C\"")),
            "objective[1].task");
  EXPECT_EQ(refused_field(with("[33.33, 100]", "[33.33, -100]")), "objective[1].matrix[1].delays_ms");
  EXPECT_EQ(refused_field(with("[33.33, 100]", "[100, 100]")), "objective[1].matrix[1].point[2]");
  EXPECT_EQ(refused_field(with("[[pilot]]\nnumber = 1\n", "")), "pilot");
  EXPECT_EQ(refused_field(with("number = 1\n[[objective]]", "number = 1\n[[pilot]]\nnumber = 1\n[[objective]]")),
            "pilot[2].number");
  EXPECT_EQ(refused_field(with("[[pilot]]\nnumber = 1", "[[pilot]]\nnumber = 1\nrole = \"copilot\"")), "pilot[1].role");
  EXPECT_EQ(refused_field(with("seed = 5", "seed = 5\ncolour = 1")), "session.colour");
  EXPECT_EQ(refused_field(with("[[objective]]\nnumber = 1", "[[objective]]\nnumber = 1\ncompensator = \"kalmann\"")),
            "objective[1].compensator");
  EXPECT_EQ(refused_field(with("[[objective]]\nnumber = 1", "[[objective]]\nnumber = 1\nreset_step_ms = 70")),
            "objective[1].reset_step_ms");  // no warm-up to reset to
  EXPECT_EQ(refused_field(with("[33.33, 100]", "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10]")), "objective[1].matrix[1]");
  EXPECT_EQ(refused_field("[session]\nseed = 1\n[[pilot]]\nnumber = 1\n"), "objective");
  EXPECT_EQ(refused_field("[session\n"), "session");  // TOML syntax
}

}  // namespace
}  // namespace reckon::conduct
