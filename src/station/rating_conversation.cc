#include "station/rating_conversation.h"

#include <SDL.h>

#include <cctype>
#include <cstdarg>
#include <cstdio>

#include "common/error.h"
#include "station/printf_text.h"

namespace reckon::station {
namespace {

constexpr std::size_t kMaxText = 1000;  // bytes of a comment or a void reason


bool enter(std::int32_t sym) { return sym == SDLK_RETURN || sym == SDLK_KP_ENTER; }

// The character an answer key stands for: y, n, or a digit (main row or keypad).
char answer_char(std::int32_t sym) {
  if (sym == SDLK_y) return 'y';
  if (sym == SDLK_n) return 'n';
  if (sym >= SDLK_0 && sym <= SDLK_9) return static_cast<char>('0' + (sym - SDLK_0));
  if (sym >= SDLK_KP_1 && sym <= SDLK_KP_9) return static_cast<char>('1' + (sym - SDLK_KP_1));
  if (sym == SDLK_KP_0) return '0';
  return 0;
}

const char* yes_no(const std::optional<bool>& v) { return !v ? "--" : *v ? "yes" : "no"; }

void add_text(std::string& s, std::string_view utf8) {
  for (char c : utf8) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 32 || u == 127 || s.size() >= kMaxText) continue;
    s += c;
  }
}

}  // namespace

std::string conductor_void_reason(std::string_view typed) {
  std::string t(typed);
  while (!t.empty() && t.back() == ' ') t.pop_back();
  return t.empty() ? "voided by the conductor" : "voided by the conductor: " + t;
}

RatingConversation::RatingConversation(conduct::FlownPass pass) : pass_(std::move(pass)) {}

bool RatingConversation::wants_text() const {
  return (phase_ == Phase::pilot && dialog_.step() == RatingDialog::Step::comment) || phase_ == Phase::void_reason;
}

bool RatingConversation::heard(Seat from) const {
  if (!panel_shown_) return true;
  return phase_ == Phase::pilot ? from == Seat::pilot_window : from == Seat::conductor_panel;
}

bool RatingConversation::key(std::int32_t sym, std::uint16_t mod, Seat from) {
  echo_ = 0;  // a text event after another key is no echo of the last
  if (mod & (KMOD_CTRL | KMOD_ALT | KMOD_GUI) || !heard(from)) return false;
  switch (phase_) {
    case Phase::pilot: return pilot_key(sym);
    case Phase::conductor:
    case Phase::void_reason: return conductor_key(sym);
    case Phase::finished: return false;
  }
  return false;
}

bool RatingConversation::pilot_key(std::int32_t sym) {
  bool taken = false;
  if (sym == SDLK_BACKSPACE) {
    taken = dialog_.key('\b');
  } else if (dialog_.step() == RatingDialog::Step::comment) {
    if (enter(sym)) taken = dialog_.key('\n');  // the letters come as text
  } else if (const char c = answer_char(sym)) {
    taken = dialog_.key(c);
    if (taken) echo_ = c;
  }
  if (dialog_.done()) phase_ = Phase::conductor;
  return taken;
}

bool RatingConversation::conductor_key(std::int32_t sym) {
  if (phase_ == Phase::void_reason) {
    if (enter(sym)) {
      conduct::PassVerdict v;
      v.kind = conduct::PassVerdict::Kind::void_and_refly;
      v.void_reason = conductor_void_reason(void_text_);
      finish(std::move(v));
      return true;
    }
    if (sym == SDLK_ESCAPE) {
      void_text_.clear();
      phase_ = Phase::conductor;
      return true;
    }
    if (sym == SDLK_BACKSPACE) {
      pop_utf8(void_text_);
      return true;
    }
    return false;  // the letters come as text
  }
  if (enter(sym)) {
    const RatingResult& r = dialog_.result();
    conduct::PassVerdict v;
    v.kind = conduct::PassVerdict::Kind::rated;
    v.cooper_harper = r.cooper_harper;
    v.pio = r.pio_rating;
    v.comment = r.comment;
    finish(std::move(v));
    return true;
  }
  if (sym == SDLK_v) {
    phase_ = Phase::void_reason;
    echo_ = 'v';
    return true;
  }
  if (sym == SDLK_q) {
    conduct::PassVerdict v;
    v.kind = conduct::PassVerdict::Kind::end_session;
    finish(std::move(v));
    return true;
  }
  return false;
}

bool RatingConversation::text(std::string_view utf8, Seat from) {
  const char echo = echo_;
  echo_ = 0;
  if (echo && utf8.size() == 1 && std::tolower(static_cast<unsigned char>(utf8[0])) == echo) return false;
  if (!wants_text() || !heard(from)) return false;
  if (phase_ == Phase::void_reason) {
    add_text(void_text_, utf8);
    return true;
  }
  std::string clean;
  add_text(clean, utf8);
  const std::size_t room = kMaxText - std::min(kMaxText, dialog_.answers().comment.size());
  if (clean.size() > room) clean.resize(room);
  for (char c : clean) dialog_.key(c);
  return !clean.empty();
}

void RatingConversation::finish(conduct::PassVerdict v) {
  RatingOutcome o;
  if (v.kind == conduct::PassVerdict::Kind::rated) o.rating = dialog_.result();
  o.verdict = std::move(v);
  outcome_ = std::move(o);
  phase_ = Phase::finished;
}

TextCard RatingConversation::pilot_card() const {
  using Step = RatingDialog::Step;
  TextCard card;
  auto line = [&](std::string t, CardStyle s) { card.lines.push_back({std::move(t), s}); };
  const RatingResult& r = dialog_.answers();
  const Step step = dialog_.step();
  line("Rate the pass", CardStyle::title);
  line("Cooper-Harper", CardStyle::heading);
  if (r.ch.controllable) line(std::string("Controllable?  ") + yes_no(r.ch.controllable), CardStyle::answer);
  if (r.ch.adequate_with_tolerable_workload)
    line(std::string("Adequate performance with a tolerable workload?  ") + yes_no(r.ch.adequate_with_tolerable_workload),
         CardStyle::answer);
  if (r.ch.satisfactory_without_improvement)
    line(std::string("Satisfactory without improvement?  ") + yes_no(r.ch.satisfactory_without_improvement),
         CardStyle::answer);
  if (r.cooper_harper > 0)
    line("Rating  " + std::to_string(r.cooper_harper) + "   " + std::string(cooper_harper_description(r.cooper_harper)),
         CardStyle::answer);
  const bool in_pio = step >= Step::pio_divergent_entering;
  if (in_pio) {
    line("PIO tendency", CardStyle::heading);
    if (r.pio.divergent_entering_loop)
      line(std::string("Divergent oscillations on entering the loop?  ") + yes_no(r.pio.divergent_entering_loop),
           CardStyle::answer);
    if (r.pio.oscillations_in_tight_control)
      line(std::string("Oscillations in abrupt manoeuvres or tight control?  ") + yes_no(r.pio.oscillations_in_tight_control),
           CardStyle::answer);
    if (r.pio.oscillations_divergent)
      line(std::string("Divergent?  ") + yes_no(r.pio.oscillations_divergent), CardStyle::answer);
    if (r.pio.undesirable_motions)
      line(std::string("Undesirable motions?  ") + yes_no(r.pio.undesirable_motions), CardStyle::answer);
    if (r.pio.task_performance_compromised)
      line(std::string("Task performance compromised?  ") + yes_no(r.pio.task_performance_compromised), CardStyle::answer);
    if (r.pio_rating > 0)
      line("PIO rating  " + std::to_string(r.pio_rating) + "   " + std::string(pio_description(r.pio_rating)),
           CardStyle::answer);
  }
  if (phase_ == Phase::pilot) {
    if (step == Step::comment) {
      line("Comment", CardStyle::heading);
      line(r.comment + "_", CardStyle::text);
      line("Type a comment.  Enter = done   Backspace = delete (empty: back)", CardStyle::keys);
    } else {
      line(dialog_.prompt(), CardStyle::question);
      if (step == Step::ch_rating) {
        for (int k : cooper_harper_ratings(cooper_harper_branch(r.ch)))
          line((k == 10 ? std::string("0 (= 10)") : std::to_string(k)) + "   " + std::string(cooper_harper_description(k)),
               CardStyle::choice);
        line("Press the rating's digit.   Backspace = back", CardStyle::keys);
      } else {
        line(std::string("Y = yes   N = no") + (step == Step::ch_controllable ? "" : "   Backspace = back"), CardStyle::keys);
      }
    }
  } else {
    line("Comment", CardStyle::heading);
    line(r.comment.empty() ? "(none)" : r.comment, CardStyle::answer);
    line(phase_ == Phase::finished ? "Rating finished." : "Thank you. The conductor is reviewing the pass.",
         CardStyle::note);
  }
  return card;
}

ConductorRating RatingConversation::conductor_rating() const {
  ConductorRating c;
  const RatingResult& r = dialog_.answers();
  switch (phase_) {
    case Phase::pilot: c.state = "pilot rating: " + dialog_.prompt(); break;
    case Phase::conductor:
      c.state = "Enter accept   V void and re-fly   Q end session";
      c.awaiting_conductor = true;
      break;
    case Phase::void_reason:
      c.state = "VOID: type a reason, Enter voids and re-flies, Esc back";
      c.awaiting_conductor = true;
      break;
    case Phase::finished:
      switch (outcome_->verdict.kind) {
        case conduct::PassVerdict::Kind::rated: c.state = "accepted"; break;
        case conduct::PassVerdict::Kind::void_and_refly: c.state = "voided: re-fly"; break;
        case conduct::PassVerdict::Kind::end_session: c.state = "session ended"; break;
      }
      break;
  }
  std::string point = pass_.point_label.empty() ? "--" : pass_.point_label;
  point += " (" + std::string(record::to_string(pass_.kind)) + "), attempt " + std::to_string(pass_.attempt);
  c.rows.push_back({"point", point});
  c.rows.push_back({"added delay", print("%.0f ms planned, %.0f ms achieved", 1e3 * pass_.planned_delay_s,
                                         1e3 * pass_.achieved_delay_s)});
  c.rows.push_back({"compensation", pass_.compensation.empty() ? "none" : pass_.compensation});
  c.rows.push_back({"task", std::string(record::to_string(pass_.task))});
  c.rows.push_back({"measured", print("RMSTE %.3f deg, desired %.1f %%, adequate %.1f %%%s", pass_.rmste_deg,
                                      pass_.percent_desired, pass_.percent_adequate, pass_.pio ? ", PIO flagged" : "")});
  std::string ch = r.cooper_harper > 0 ? std::to_string(r.cooper_harper) : "--";
  ch += print("   (controllable %s, adequate %s, satisfactory %s)", yes_no(r.ch.controllable),
              yes_no(r.ch.adequate_with_tolerable_workload), yes_no(r.ch.satisfactory_without_improvement));
  c.rows.push_back({"Cooper-Harper", ch});
  c.rows.push_back({"PIO", r.pio_rating > 0 ? std::to_string(r.pio_rating) : "--"});
  c.rows.push_back({"comment", r.comment.empty() ? "--" : r.comment});
  if (phase_ == Phase::void_reason) c.rows.push_back({"void reason", conductor_void_reason(void_text_)});
  return c;
}

}  // namespace reckon::station
