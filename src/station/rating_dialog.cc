#include "station/rating_dialog.h"

#include "common/error.h"

namespace reckon::station {

void pop_utf8(std::string& s) {
  // Continuation bytes are 10xxxxxx: drop them and their lead byte.
  while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
  if (!s.empty()) s.pop_back();
}

std::string RatingDialog::prompt() const {
  switch (step_) {
    case Step::ch_controllable: return "Cooper-Harper: is it controllable?";
    case Step::ch_adequate: return "Cooper-Harper: is adequate performance attainable with a tolerable pilot workload?";
    case Step::ch_satisfactory: return "Cooper-Harper: is it satisfactory without improvement?";
    case Step::ch_rating: {
      const auto allowed = cooper_harper_ratings(cooper_harper_branch(r_.ch));
      return "Cooper-Harper rating (" + std::string(to_string(cooper_harper_branch(r_.ch))) + "): " +
             (allowed.size() == 1 ? std::string("10") : std::to_string(allowed.front()) + "-" + std::to_string(allowed.back()));
    }
    case Step::pio_divergent_entering: return "PIO: with the pilot entering the loop, do divergent oscillations occur?";
    case Step::pio_oscillations: return "PIO: do oscillations occur in abrupt manoeuvres or tight control?";
    case Step::pio_divergent: return "PIO: are the oscillations divergent?";
    case Step::pio_undesirable: return "PIO: do undesirable motions tend to occur?";
    case Step::pio_task: return "PIO: is task performance compromised?";
    case Step::comment: return "Comment (Enter to finish)";
    case Step::done: return "Rated: CHR " + std::to_string(r_.cooper_harper) + ", PIOR " + std::to_string(r_.pio_rating);
  }
  return {};
}

std::string RatingDialog::keys() const {
  switch (step_) {
    case Step::ch_rating: return cooper_harper_branch(r_.ch) == CooperHarperBranch::uncontrollable ? "0 (= 10)" : "digit";
    case Step::comment: return "text, Enter";
    case Step::done: return "";
    default: return "y / n";
  }
}

void RatingDialog::answer(bool yes) {
  history_.push_back(step_);
  switch (step_) {
    case Step::ch_controllable:
      r_.ch.controllable = yes;
      step_ = yes ? Step::ch_adequate : Step::ch_rating;
      break;
    case Step::ch_adequate:
      r_.ch.adequate_with_tolerable_workload = yes;
      step_ = yes ? Step::ch_satisfactory : Step::ch_rating;
      break;
    case Step::ch_satisfactory:
      r_.ch.satisfactory_without_improvement = yes;
      step_ = Step::ch_rating;
      break;
    case Step::pio_divergent_entering:
      r_.pio.divergent_entering_loop = yes;
      step_ = yes ? Step::comment : Step::pio_oscillations;
      break;
    case Step::pio_oscillations:
      r_.pio.oscillations_in_tight_control = yes;
      step_ = yes ? Step::pio_divergent : Step::pio_undesirable;
      break;
    case Step::pio_divergent:
      r_.pio.oscillations_divergent = yes;
      step_ = Step::comment;
      break;
    case Step::pio_undesirable:
      r_.pio.undesirable_motions = yes;
      step_ = yes ? Step::pio_task : Step::comment;
      break;
    case Step::pio_task:
      r_.pio.task_performance_compromised = yes;
      step_ = Step::comment;
      break;
    default:
      history_.pop_back();
      return;
  }
  if (step_ == Step::comment) r_.pio_rating = pio_rating(r_.pio);
}

// Undo the last answer: clear what it set.
void RatingDialog::back() {
  if (history_.empty()) return;
  step_ = history_.back();
  history_.pop_back();
  switch (step_) {
    case Step::ch_controllable: r_.ch.controllable.reset(); break;
    case Step::ch_adequate: r_.ch.adequate_with_tolerable_workload.reset(); break;
    case Step::ch_satisfactory: r_.ch.satisfactory_without_improvement.reset(); break;
    case Step::ch_rating: r_.cooper_harper = 0; break;
    case Step::pio_divergent_entering: r_.pio.divergent_entering_loop.reset(); break;
    case Step::pio_oscillations: r_.pio.oscillations_in_tight_control.reset(); break;
    case Step::pio_divergent: r_.pio.oscillations_divergent.reset(); break;
    case Step::pio_undesirable: r_.pio.undesirable_motions.reset(); break;
    case Step::pio_task: r_.pio.task_performance_compromised.reset(); break;
    default: break;
  }
  r_.pio_rating = 0;
}

bool RatingDialog::key(char c) {
  if (step_ == Step::done) return false;
  if (step_ == Step::comment) {
    if (c == '\n') {
      check_cooper_harper(r_.ch, r_.cooper_harper);
      check_pio(r_.pio, r_.pio_rating);
      history_.push_back(step_);
      step_ = Step::done;
      return true;
    }
    if (c == '\b') {
      if (r_.comment.empty()) back();
      else pop_utf8(r_.comment);
      return true;
    }
    if (static_cast<unsigned char>(c) < 32) return false;
    r_.comment += c;
    return true;
  }
  if (c == '\b') {
    back();
    return true;
  }
  if (step_ == Step::ch_rating) {
    if (c < '0' || c > '9') return false;
    const int rating = c == '0' ? 10 : c - '0';
    for (int allowed : cooper_harper_ratings(cooper_harper_branch(r_.ch)))
      if (allowed == rating) {
        r_.cooper_harper = rating;
        history_.push_back(step_);
        step_ = Step::pio_divergent_entering;
        return true;
      }
    return false;  // outside the branch: refused
  }
  if (c == 'y' || c == 'Y' || c == 'n' || c == 'N') {
    answer(c == 'y' || c == 'Y');
    return true;
  }
  return false;
}

const RatingResult& RatingDialog::result() const {
  if (step_ != Step::done) throw InputError("rating", prompt(), "the rating dialog is not finished");
  return r_;
}

}  // namespace reckon::station
