// The Cooper-Harper and PIO decision trees (criteria.md section 6): every
// path, every contradiction refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.h"
#include "station/rating_scales.h"

namespace reckon::station {
namespace {

TEST(CooperHarper, EachBranchAllowsItsThreeRatingsOrTen) {
  const CooperHarperAnswers satisfactory{true, true, true}, warranted{true, true, false}, required{true, false, {}},
      uncontrollable{false, {}, {}};
  EXPECT_EQ(cooper_harper_branch(satisfactory), CooperHarperBranch::satisfactory);
  EXPECT_EQ(cooper_harper_branch(warranted), CooperHarperBranch::improvement_warranted);
  EXPECT_EQ(cooper_harper_branch(required), CooperHarperBranch::improvement_required);
  EXPECT_EQ(cooper_harper_branch(uncontrollable), CooperHarperBranch::uncontrollable);
  const std::pair<CooperHarperAnswers, std::vector<int>> cases[] = {
      {satisfactory, {1, 2, 3}}, {warranted, {4, 5, 6}}, {required, {7, 8, 9}}, {uncontrollable, {10}}};
  for (const auto& [answers, allowed] : cases) {
    EXPECT_EQ(cooper_harper_ratings(cooper_harper_branch(answers)), allowed);
    for (int r = 1; r <= 10; ++r) {
      const bool ok = std::find(allowed.begin(), allowed.end(), r) != allowed.end();
      if (ok) EXPECT_NO_THROW(check_cooper_harper(answers, r)) << r;
      else EXPECT_THROW(check_cooper_harper(answers, r), InputError) << r;
    }
  }
}

TEST(CooperHarper, LevelsAreThoseOfThesisSection231) {
  const int level[] = {0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4};
  for (int r = 1; r <= 10; ++r) EXPECT_EQ(cooper_harper_level(r), level[r]) << r;
  EXPECT_THROW(cooper_harper_level(0), InputError);
  EXPECT_THROW(cooper_harper_level(11), InputError);
}

TEST(CooperHarper, AQuestionUnansweredOrNotAskedIsRefusedByName) {
  try {
    cooper_harper_branch({true, {}, {}});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "cooper_harper.adequate_with_tolerable_workload");
  }
  try {
    cooper_harper_branch({false, true, {}});  // an uncontrollable aircraft is not asked about performance
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "cooper_harper.adequate_with_tolerable_workload");
  }
  EXPECT_THROW(cooper_harper_branch({true, false, true}), InputError);
  EXPECT_THROW(cooper_harper_branch({}), InputError);
}

TEST(Pio, EveryPathGivesItsRating) {
  EXPECT_EQ(pio_rating({true, {}, {}, {}, {}}), 6);
  EXPECT_EQ(pio_rating({false, true, true, {}, {}}), 5);
  EXPECT_EQ(pio_rating({false, true, false, {}, {}}), 4);
  EXPECT_EQ(pio_rating({false, false, {}, true, true}), 3);
  EXPECT_EQ(pio_rating({false, false, {}, true, false}), 2);
  EXPECT_EQ(pio_rating({false, false, {}, false, {}}), 1);
  EXPECT_NO_THROW(check_pio({false, true, true, {}, {}}, 5));
  try {
    check_pio({false, true, true, {}, {}}, 3);  // divergent oscillations cannot be a 3
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pio");
    EXPECT_NE(std::string(e.what()).find("PIOR 5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pio_rating({true, false, {}, {}, {}}), InputError);       // asked past a 6
  EXPECT_THROW(pio_rating({false, false, true, false, {}}), InputError); // divergence without oscillation
  EXPECT_THROW(pio_rating({false, {}, {}, {}, {}}), InputError);         // unanswered
}

}  // namespace
}  // namespace reckon::station

#include "station/rating_dialog.h"

namespace reckon::station {
namespace {

void type(RatingDialog& d, const std::string& keys) {
  for (char c : keys) d.key(c);
}

TEST(RatingDialog, KeysAloneWalkBothTreesAndTheComment) {
  RatingDialog d;
  // Controllable, adequate, not satisfactory -> 4-6; 5; no divergence on
  // entering the loop, oscillations in tight control, not divergent -> 4.
  type(d, "yyn");
  EXPECT_EQ(d.step(), RatingDialog::Step::ch_rating);
  EXPECT_NE(d.prompt().find("4-6"), std::string::npos) << d.prompt();
  EXPECT_FALSE(d.key('2'));  // outside the branch: refused, still asked
  EXPECT_EQ(d.step(), RatingDialog::Step::ch_rating);
  type(d, "5nyn");
  EXPECT_EQ(d.step(), RatingDialog::Step::comment);
  type(d, "bobblz\bes at the step\n");
  ASSERT_TRUE(d.done());
  const RatingResult& r = d.result();
  EXPECT_EQ(r.cooper_harper, 5);
  EXPECT_EQ(r.pio_rating, 4);
  EXPECT_EQ(r.comment, "bobbles at the step");
}

TEST(RatingDialog, UncontrollableIsTenAndBackspaceUndoesAnswers) {
  RatingDialog d;
  type(d, "n");
  EXPECT_FALSE(d.key('9'));
  type(d, "0y");  // CHR 10; divergent entering the loop: PIOR 6
  EXPECT_EQ(d.step(), RatingDialog::Step::comment);
  type(d, "\b\b");  // back over the PIO answer and the rating
  EXPECT_EQ(d.step(), RatingDialog::Step::ch_rating);
  type(d, "\b");
  EXPECT_EQ(d.step(), RatingDialog::Step::ch_controllable);
  type(d, "yyy2nnn\n");  // CHR 2, PIOR 1, no comment
  ASSERT_TRUE(d.done());
  EXPECT_EQ(d.result().cooper_harper, 2);
  EXPECT_EQ(d.result().pio_rating, 1);
  RatingDialog open;
  EXPECT_THROW(open.result(), InputError);
}

}  // namespace
}  // namespace reckon::station
