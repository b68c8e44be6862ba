#pragma once
// The two rating scales asked after every pass (issue 14 item 3), as the
// decision trees the pilot walks (../shared/reference/criteria.md section 6):
//
// Cooper-Harper (NASA TN D-5153; thesis Figure 2.6), read from the bottom:
//   1. controllable?                                  no  -> 10
//   2. adequate performance with tolerable workload?  no  -> 7, 8 or 9
//   3. satisfactory without improvement?              no  -> 4, 5 or 6
//                                                     yes -> 1, 2 or 3
// PIO tendency (MIL-STD-1797A; thesis Figure 4.17), worst case first:
//   1. divergent oscillations when entering the loop?      yes -> 6
//   2. oscillations in abrupt manoeuvres or tight control? yes -> divergent? 5 : 4
//   3. undesirable motions?                                no  -> 1
//   4. task performance compromised?                       no  -> 2, yes -> 3
// The PIO tree decides the rating; the Cooper-Harper tree decides a branch
// and the pilot chooses the rating within it. A rating that contradicts its
// own answers is refused (InputError naming the field).
#include <optional>
#include <string_view>
#include <vector>

namespace reckon::station {

enum class CooperHarperBranch { satisfactory, improvement_warranted, improvement_required, uncontrollable };
std::string_view to_string(CooperHarperBranch b);

struct CooperHarperAnswers {
  std::optional<bool> controllable;
  std::optional<bool> adequate_with_tolerable_workload;  // asked when controllable
  std::optional<bool> satisfactory_without_improvement;  // asked when adequate
};

// The branch the answers lead to; InputError naming the first question
// left unanswered, or answered although the tree never asks it.
CooperHarperBranch cooper_harper_branch(const CooperHarperAnswers& a);
// The ratings a branch allows: {1, 2, 3}, {4, 5, 6}, {7, 8, 9} or {10}.
std::vector<int> cooper_harper_ratings(CooperHarperBranch b);
// The scale's words for a rating (criteria.md 6.1 and 6.2), shown beside
// the choices: "Minor but annoying deficiencies: desired performance needs
// moderate compensation". InputError outside 1-10 / 1-6.
std::string_view cooper_harper_description(int rating);
std::string_view pio_description(int rating);
// Level 1 (CHR 1-3), 2 (4-6), 3 (7-9), 4 (10): thesis 2.3.1.
int cooper_harper_level(int rating);
// InputError("cooper_harper", rating, ...) unless the rating lies in the
// answers' branch.
void check_cooper_harper(const CooperHarperAnswers& a, int rating);

struct PioAnswers {
  std::optional<bool> divergent_entering_loop;
  std::optional<bool> oscillations_in_tight_control;  // asked when not divergent entering the loop
  std::optional<bool> oscillations_divergent;         // asked when oscillations occur
  std::optional<bool> undesirable_motions;            // asked when no oscillations
  std::optional<bool> task_performance_compromised;   // asked when undesirable motions
};

// The PIO rating (1-6) the answers give; InputError as for Cooper-Harper.
int pio_rating(const PioAnswers& a);
// InputError("pio", rating, ...) unless it is what the answers give.
void check_pio(const PioAnswers& a, int rating);

}  // namespace reckon::station
