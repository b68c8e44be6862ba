#include "station/rating_scales.h"

#include <string>

#include "common/error.h"

namespace reckon::station {

namespace {
bool need(const std::optional<bool>& v, const char* field) {
  if (!v) throw InputError(field, "(unanswered)", "the rating tree asks this question here");
  return *v;
}
void must_not(const std::optional<bool>& v, const char* field, const char* why) {
  if (v) throw InputError(field, *v ? "yes" : "no", std::string("the tree does not ask this question: ") + why);
}
}  // namespace

std::string_view to_string(CooperHarperBranch b) {
  switch (b) {
    case CooperHarperBranch::satisfactory: return "satisfactory without improvement";
    case CooperHarperBranch::improvement_warranted: return "deficiencies warrant improvement";
    case CooperHarperBranch::improvement_required: return "deficiencies require improvement";
    case CooperHarperBranch::uncontrollable: return "improvement mandatory";
  }
  return "?";
}

CooperHarperBranch cooper_harper_branch(const CooperHarperAnswers& a) {
  if (!need(a.controllable, "cooper_harper.controllable")) {
    must_not(a.adequate_with_tolerable_workload, "cooper_harper.adequate_with_tolerable_workload", "not controllable");
    must_not(a.satisfactory_without_improvement, "cooper_harper.satisfactory_without_improvement", "not controllable");
    return CooperHarperBranch::uncontrollable;
  }
  if (!need(a.adequate_with_tolerable_workload, "cooper_harper.adequate_with_tolerable_workload")) {
    must_not(a.satisfactory_without_improvement, "cooper_harper.satisfactory_without_improvement",
             "adequate performance is not attainable");
    return CooperHarperBranch::improvement_required;
  }
  return need(a.satisfactory_without_improvement, "cooper_harper.satisfactory_without_improvement")
             ? CooperHarperBranch::satisfactory
             : CooperHarperBranch::improvement_warranted;
}

std::vector<int> cooper_harper_ratings(CooperHarperBranch b) {
  switch (b) {
    case CooperHarperBranch::satisfactory: return {1, 2, 3};
    case CooperHarperBranch::improvement_warranted: return {4, 5, 6};
    case CooperHarperBranch::improvement_required: return {7, 8, 9};
    case CooperHarperBranch::uncontrollable: return {10};
  }
  return {};
}

std::string_view cooper_harper_description(int rating) {
  static constexpr std::string_view words[] = {
      "Excellent, highly desirable: pilot compensation not a factor for desired performance",
      "Good, negligible deficiencies: pilot compensation not a factor for desired performance",
      "Fair, some mildly unpleasant deficiencies: minimal compensation for desired performance",
      "Minor but annoying deficiencies: desired performance needs moderate compensation",
      "Moderately objectionable deficiencies: adequate performance needs considerable compensation",
      "Very objectionable but tolerable deficiencies: adequate performance needs extensive compensation",
      "Major deficiencies: adequate performance not attainable with maximum tolerable compensation",
      "Major deficiencies: considerable compensation needed just for control",
      "Major deficiencies: intense compensation needed to retain control",
      "Major deficiencies: control will be lost during some part of the required operation"};
  if (rating < 1 || rating > 10) throw InputError("cooper_harper", std::to_string(rating), "must be 1-10");
  return words[rating - 1];
}

std::string_view pio_description(int rating) {
  static constexpr std::string_view words[] = {
      "No tendency for the pilot to induce undesirable motions",
      "Undesirable motions in abrupt manoeuvres or tight control; pilot technique prevents or removes them",
      "Undesirable motions easily induced; prevented only at the cost of task performance or considerable effort",
      "Oscillations in abrupt manoeuvres or tight control; the pilot must reduce gain or abandon the task",
      "Divergent oscillations in abrupt manoeuvres or tight control; the pilot must open the loop",
      "Normal pilot control or a disturbance may cause divergent oscillation; the pilot must open the loop"};
  if (rating < 1 || rating > 6) throw InputError("pio", std::to_string(rating), "must be 1-6");
  return words[rating - 1];
}

int cooper_harper_level(int rating) {
  if (rating < 1 || rating > 10) throw InputError("cooper_harper", std::to_string(rating), "must be 1-10");
  return rating <= 3 ? 1 : rating <= 6 ? 2 : rating <= 9 ? 3 : 4;
}

void check_cooper_harper(const CooperHarperAnswers& a, int rating) {
  const CooperHarperBranch b = cooper_harper_branch(a);
  for (int r : cooper_harper_ratings(b))
    if (r == rating) return;
  const auto allowed = cooper_harper_ratings(b);
  const std::string range = allowed.size() == 1 ? "10" : std::to_string(allowed.front()) + "-" + std::to_string(allowed.back());
  throw InputError("cooper_harper", std::to_string(rating),
                   "contradicts the answers (" + std::string(to_string(b)) + ": " + range + ")");
}

int pio_rating(const PioAnswers& a) {
  if (need(a.divergent_entering_loop, "pio.divergent_entering_loop")) {
    must_not(a.oscillations_in_tight_control, "pio.oscillations_in_tight_control", "divergent when entering the loop");
    must_not(a.oscillations_divergent, "pio.oscillations_divergent", "divergent when entering the loop");
    must_not(a.undesirable_motions, "pio.undesirable_motions", "divergent when entering the loop");
    must_not(a.task_performance_compromised, "pio.task_performance_compromised", "divergent when entering the loop");
    return 6;
  }
  if (need(a.oscillations_in_tight_control, "pio.oscillations_in_tight_control")) {
    must_not(a.undesirable_motions, "pio.undesirable_motions", "oscillations occur");
    must_not(a.task_performance_compromised, "pio.task_performance_compromised", "oscillations occur");
    return need(a.oscillations_divergent, "pio.oscillations_divergent") ? 5 : 4;
  }
  must_not(a.oscillations_divergent, "pio.oscillations_divergent", "no oscillations occur");
  if (!need(a.undesirable_motions, "pio.undesirable_motions")) {
    must_not(a.task_performance_compromised, "pio.task_performance_compromised", "no undesirable motions");
    return 1;
  }
  return need(a.task_performance_compromised, "pio.task_performance_compromised") ? 3 : 2;
}

void check_pio(const PioAnswers& a, int rating) {
  const int r = pio_rating(a);
  if (r != rating)
    throw InputError("pio", std::to_string(rating), "contradicts the answers, which give PIOR " + std::to_string(r));
}

}  // namespace reckon::station
