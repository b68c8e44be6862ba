// The rating dialog without a window (issue 14 item 3): the hand-over
// between the loop thread and the display thread, the key routing of a
// pass's rating (pilot's dialog, conductor's verdict) fed SDL key codes and
// typed text as the event pump gives them, the DialogRater over both, and
// the verdicts in a real session database.
#include <SDL.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <unistd.h>

#include "common/error.h"
#include "record/session_reader.h"
#include "station/dialog_rater.h"
#include "station/pass_verdict.h"
#include "station/rating_conversation.h"
#include "station/rating_handover.h"
#include "station/station_recording.h"

namespace reckon::station {
namespace {

using Kind = conduct::PassVerdict::Kind;
using Phase = RatingConversation::Phase;

conduct::FlownPass a_pass() {
  conduct::FlownPass p;
  p.point_label = "1214";
  p.planned_delay_s = 0.2333;
  p.achieved_delay_s = 0.2333;
  p.compensation = "kalman";
  p.rmste_deg = 0.812;
  p.percent_desired = 41.5;
  return p;
}

// What SDL gives for a key the pilot presses: SDL_KEYDOWN, then (text input
// on, a printable key) its SDL_TEXTINPUT.
void press(RatingConversation& c, SDL_Keycode k, Seat seat = Seat::pilot_window, const char* echo = nullptr) {
  c.key(k, KMOD_NONE, seat);
  if (echo) c.text(echo, seat);
}
// Keys y/n/digits with their echo, as a window with text input on sends them.
void answers(RatingConversation& c, const std::string& keys, Seat seat = Seat::pilot_window) {
  for (char ch : keys) {
    const char text[2] = {ch, 0};
    press(c, static_cast<SDL_Keycode>(ch), seat, text);
  }
}
// A comment typed: each character's key (ignored) and its text.
void type(RatingConversation& c, const std::string& s, Seat seat = Seat::pilot_window) {
  for (char ch : s) {
    const char text[2] = {ch, 0};
    press(c, ch == ' ' ? SDLK_SPACE : static_cast<SDL_Keycode>(ch), seat, text);
  }
}

TEST(RatingConversation, KeysGiveCooperHarper4Pio2WithTheCommentAndTheConductorAccepts) {
  RatingConversation c(a_pass());
  // Controllable, adequate, not satisfactory -> 4-6; CHR 4. PIO: not
  // divergent entering the loop, no oscillations, undesirable motions, task
  // not compromised -> PIOR 2 (Figure 4.17).
  answers(c, "yyn4nnyn");
  EXPECT_EQ(c.dialog().step(), RatingDialog::Step::comment);
  EXPECT_TRUE(c.wants_text());
  // The 'n' that led here echoed as text: not in the comment. Space and 't'
  // are the comment's, not the conductor's (the pump captures them).
  type(c, "slight bobble at t=6");
  press(c, SDLK_BACKSPACE);
  type(c, "7");
  EXPECT_EQ(c.dialog().answers().comment, "slight bobble at t=7");
  press(c, SDLK_RETURN);
  EXPECT_EQ(c.phase(), Phase::conductor);
  EXPECT_FALSE(c.wants_text());
  // With the panel shown, the pilot's second Enter does not accept.
  EXPECT_FALSE(c.key(SDLK_RETURN, KMOD_NONE, Seat::pilot_window));
  EXPECT_EQ(c.phase(), Phase::conductor);
  EXPECT_TRUE(c.key(SDLK_RETURN, KMOD_NONE, Seat::conductor_panel));
  ASSERT_EQ(c.phase(), Phase::finished);
  const RatingOutcome& o = *c.outcome();
  EXPECT_EQ(o.verdict.kind, Kind::rated);
  EXPECT_EQ(o.verdict.cooper_harper, 4);
  EXPECT_EQ(o.verdict.pio, 2);
  EXPECT_EQ(o.verdict.comment, "slight bobble at t=7");
  ASSERT_TRUE(o.rating);
  EXPECT_EQ(cooper_harper_branch(o.rating->ch), CooperHarperBranch::improvement_warranted);
  EXPECT_EQ(pio_rating(o.rating->pio), 2);
}

TEST(RatingConversation, OutOfBranchDigitsModifiedKeysAndTheWrongSeatAreIgnored) {
  RatingConversation c(a_pass());
  answers(c, "yyy");  // satisfactory: 1-3
  EXPECT_FALSE(c.key(SDLK_5, KMOD_NONE));  // outside the branch
  EXPECT_FALSE(c.key(SDLK_2, KMOD_LCTRL));
  EXPECT_FALSE(c.key(SDLK_2, KMOD_NONE, Seat::conductor_panel));  // the pilot answers in his window
  EXPECT_EQ(c.dialog().step(), RatingDialog::Step::ch_rating);
  EXPECT_TRUE(c.key(SDLK_KP_2, KMOD_NONE));  // the keypad's digits too
  EXPECT_EQ(c.dialog().answers().cooper_harper, 2);
  EXPECT_FALSE(c.text("n"));  // text outside the comment means nothing
  EXPECT_EQ(c.dialog().step(), RatingDialog::Step::pio_divergent_entering);
  // Without a panel (one seat) the conductor's keys come from the pilot's window.
  answers(c, "nnn");  // PIOR 1
  press(c, SDLK_RETURN);
  c.set_panel_shown(false);
  EXPECT_TRUE(c.key(SDLK_RETURN, KMOD_NONE, Seat::pilot_window));
  EXPECT_EQ(c.outcome()->verdict.cooper_harper, 2);
  EXPECT_EQ(c.outcome()->verdict.pio, 1);
  EXPECT_EQ(c.outcome()->verdict.comment, "");
}

TEST(RatingConversation, VoidTakesAReasonAndEscGoesBack) {
  RatingConversation c(a_pass());
  answers(c, "n0y");  // CHR 10, PIOR 6
  press(c, SDLK_RETURN);
  ASSERT_EQ(c.phase(), Phase::conductor);
  press(c, SDLK_v, Seat::conductor_panel, "v");  // the 'v' echo is not the reason
  EXPECT_EQ(c.phase(), Phase::void_reason);
  EXPECT_TRUE(c.wants_text());
  press(c, SDLK_ESCAPE, Seat::conductor_panel);
  EXPECT_EQ(c.phase(), Phase::conductor);
  press(c, SDLK_v, Seat::conductor_panel, "v");
  type(c, "stick slipped", Seat::conductor_panel);
  press(c, SDLK_RETURN, Seat::conductor_panel);
  ASSERT_EQ(c.phase(), Phase::finished);
  EXPECT_EQ(c.outcome()->verdict.kind, Kind::void_and_refly);
  EXPECT_EQ(c.outcome()->verdict.void_reason, "voided by the conductor: stick slipped");
  EXPECT_FALSE(c.outcome()->rating);
  EXPECT_EQ(conductor_void_reason("  "), "voided by the conductor");

  RatingConversation q(a_pass());
  answers(q, "n0y");
  press(q, SDLK_RETURN);
  press(q, SDLK_q, Seat::conductor_panel, "q");
  EXPECT_EQ(q.outcome()->verdict.kind, Kind::end_session);
}

TEST(RatingConversation, BackspaceDeletesAWholeUtf8CharacterThenGoesBack) {
  RatingConversation c(a_pass());
  answers(c, "yyy1nnn");
  c.text("\xc3\xa9");  // e-acute: two bytes
  EXPECT_EQ(c.dialog().answers().comment, "\xc3\xa9");
  press(c, SDLK_BACKSPACE);
  EXPECT_EQ(c.dialog().answers().comment, "");
  press(c, SDLK_BACKSPACE);  // an empty comment: back to the last PIO question
  EXPECT_EQ(c.dialog().step(), RatingDialog::Step::pio_undesirable);
  EXPECT_FALSE(c.wants_text());
}

// Every step the pilot sees: the configuration (delay, compensator, point)
// never appears on the pilot's card; the conductor's rows carry it. (The
// scale's own words speak of the pilot's "compensation": that is allowed.)
TEST(RatingConversation, ThePilotsCardNeverShowsTheConfiguration) {
  RatingConversation c(a_pass());
  const std::string keys = "yyn5nynn";  // CHR 5; PIO: oscillations, not divergent -> 4
  std::vector<std::string> cards;
  cards.push_back(c.pilot_card().all_text());
  for (char k : keys) {
    answers(c, std::string(1, k));
    cards.push_back(c.pilot_card().all_text());
  }
  type(c, "ok");
  cards.push_back(c.pilot_card().all_text());
  press(c, SDLK_RETURN);
  cards.push_back(c.pilot_card().all_text());
  for (const std::string& card : cards) {
    for (const char* secret : {"233", "0.23", "kalman", "1214", "delay", "compensator", "predict", " ms"})
      EXPECT_EQ(card.find(secret), std::string::npos) << secret << " on the pilot's card:\n" << card;
  }
  EXPECT_NE(cards[0].find("controllable?"), std::string::npos) << cards[0];
  EXPECT_NE(cards[3].find("5   Moderately objectionable"), std::string::npos) << cards[3];
  EXPECT_NE(cards.back().find("PIO rating  4"), std::string::npos) << cards.back();
  std::string conductor;
  for (const auto& [label, value] : c.conductor_rating().rows) conductor += label + ": " + value + "\n";
  EXPECT_NE(conductor.find("233 ms planned"), std::string::npos) << conductor;
  EXPECT_NE(conductor.find("kalman"), std::string::npos) << conductor;
  EXPECT_NE(conductor.find("1214"), std::string::npos) << conductor;
  EXPECT_NE(conductor.find("Cooper-Harper: 5"), std::string::npos) << conductor;
  EXPECT_TRUE(c.conductor_rating().awaiting_conductor);
}

// ---- the hand-over between the threads ------------------------------------

TEST(RatingHandover, TheLoopWaitsForTheDisplaysAnswerAndLateAnswersAreIgnored) {
  RatingHandover h;
  std::optional<RatingOutcome> got;
  std::thread loop([&] { got = h.ask(a_pass(), [] { return false; }); });
  std::optional<RatingRequest> req;
  for (int k = 0; k < 2000 && !req; ++k) {
    req = h.take();
    if (!req) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(req);
  EXPECT_EQ(req->pass.point_label, "1214");
  EXPECT_FALSE(h.take());  // taken once
  EXPECT_TRUE(h.waiting());
  RatingOutcome o;
  o.verdict.kind = Kind::end_session;
  EXPECT_FALSE(h.answer(req->id + 1, o));  // not the request waited for
  EXPECT_TRUE(h.answer(req->id, o));
  loop.join();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->verdict.kind, Kind::end_session);
  EXPECT_FALSE(h.waiting());
  EXPECT_FALSE(h.answer(req->id, o));  // answered already: nobody waits
}

TEST(RatingHandover, AStopFlagOrACancelEndsTheWaitWithoutAnAnswer) {
  RatingHandover h;
  std::atomic<bool> stop{false};
  const auto t0 = std::chrono::steady_clock::now();
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = true;  // set without the hand-over's mutex, as the display's controls are
  });
  const auto got = h.ask(a_pass(), [&] { return stop.load(); }, 0.02);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  setter.join();
  EXPECT_FALSE(got);
  EXPECT_GE(waited, 0.1);
  EXPECT_LT(waited, 1.0);  // the 20 ms poll, with room for a loaded machine
  EXPECT_FALSE(h.take());  // the request given up is gone

  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    h.cancel();
  });
  EXPECT_FALSE(h.ask(a_pass(), [] { return false; }, 10.0));  // woken by the cancel, not the 10 s poll
  canceller.join();
  EXPECT_FALSE(h.ask(a_pass(), [] { return false; }));  // after a cancel: at once
}

// ---- the DialogRater over both, as the loop and the display run it --------

// The display thread's part: takes the request and types `script` into a
// RatingConversation (pilot keys, then the conductor's at the panel).
struct Display {
  RatingHandover& h;
  std::function<void(RatingConversation&)> script;
  std::thread t;
  void start() {
    t = std::thread([this] {
      std::optional<RatingRequest> req;
      while (!(req = h.take())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      RatingConversation c(req->pass);
      script(c);
      if (c.outcome()) h.answer(req->id, *c.outcome());
    });
  }
};

TEST(DialogRater, ReturnsTheVerdictTypedAtTheDisplayThread) {
  RatingHandover h;
  std::atomic<bool> stop{false};
  DialogRater rater(h, stop);
  Display d{h, [](RatingConversation& c) {
              answers(c, "yyn4nnyn");
              type(c, "fine");
              press(c, SDLK_RETURN);
              press(c, SDLK_RETURN, Seat::conductor_panel);
            }, {}};
  d.start();
  const conduct::PassVerdict v = rater.rate(a_pass());
  d.t.join();
  EXPECT_EQ(v.kind, Kind::rated);
  EXPECT_EQ(v.cooper_harper, 4);
  EXPECT_EQ(v.pio, 2);
  EXPECT_EQ(v.comment, "fine");
}

TEST(DialogRater, EndsTheSessionWhenTheRunStopsWhileNobodyAnswers) {
  RatingHandover h;
  std::atomic<bool> stop{false}, interrupted{false};
  DialogRater rater(h, stop, &interrupted);
  std::thread signal([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(80));
    interrupted = true;  // SIGTERM
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(rater.rate(a_pass()).kind, Kind::end_session);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  signal.join();
}

TEST(DialogRater, NeverReturnsARatingThatContradictsItsBranch) {
  RatingHandover h;
  std::atomic<bool> stop{false};
  DialogRater rater(h, stop);
  std::thread display([&] {
    std::optional<RatingRequest> req;
    while (!(req = h.take())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    RatingOutcome bad;  // a 2 on the "deficiencies warrant improvement" branch (4-6)
    bad.verdict.kind = Kind::rated;
    bad.verdict.cooper_harper = 2;
    bad.verdict.pio = 1;
    bad.rating = RatingResult{{true, true, false}, 2, {false, false, {}, false, {}}, 1, ""};
    h.answer(req->id, bad);
  });
  try {
    (void)rater.rate(a_pass());
    ADD_FAILURE() << "a contradicting rating was returned";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "cooper_harper");
  }
  display.join();
}

// ---- the verdicts in the session database ---------------------------------

struct Temp {
  Temp() : dir(std::filesystem::temp_directory_path() / ("rating-handover-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~Temp() { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

TEST(RatePass, StoresTheRatingVoidsWithTheReasonAndStopsOnEndSession) {
  Temp t;
  RecordingPlan p;
  p.db = (t.dir / "s.db").string();
  p.pilot.number = 3;
  p.test_point.number = 1131;
  p.test_point.added_delay_s = 0.2;
  p.test_point.compensation = "kalman";
  p.test_point.planned_order = 1;
  StationRecording rec(p);
  RatingHandover h;
  std::atomic<bool> stop{false};
  DialogRater rater(h, stop);
  auto fly = [&](const std::function<void(RatingConversation&)>& script, int attempt) {
    rec.begin_pass();
    PassSummary ps;
    ps.pass_id = rec.pass();
    ps.rmste_deg = ps.rmsde_deg = 1.0;
    ps.planned_delay_s = 0.2;
    rec.finish_pass({});
    Display d{h, script, {}};
    d.start();
    const AfterPass next = rate_pass(&rater, &rec, ps, attempt);
    d.t.join();
    return next;
  };
  std::string seen_label;
  EXPECT_EQ(fly([&](RatingConversation& c) {
              seen_label = c.conductor_rating().rows.at(0).second;
              answers(c, "yyn4nnyn");
              type(c, "a comment");
              press(c, SDLK_RETURN);
              press(c, SDLK_RETURN, Seat::conductor_panel);
            }, 1),
            AfterPass::next);
  EXPECT_EQ(seen_label, "1131 (matrix), attempt 1");
  EXPECT_EQ(fly([&](RatingConversation& c) {
              answers(c, "yyy1nnn");
              press(c, SDLK_RETURN);
              press(c, SDLK_v, Seat::conductor_panel, "v");
              type(c, "gust", Seat::conductor_panel);
              press(c, SDLK_RETURN, Seat::conductor_panel);
            }, 1),
            AfterPass::refly);
  EXPECT_EQ(fly([&](RatingConversation& c) {
              answers(c, "yyy1nnn");
              press(c, SDLK_RETURN);
              press(c, SDLK_q, Seat::conductor_panel, "q");
            }, 2),
            AfterPass::stop);
  // An aborted pass is not asked about.
  PassSummary aborted;
  aborted.pass_id = 99;
  aborted.completed = false;
  EXPECT_EQ(rate_pass(&rater, &rec, aborted, 1), AfterPass::next);

  const record::SessionReader r(p.db);
  const auto passes = r.passes();
  ASSERT_EQ(passes.size(), 3u);
  EXPECT_EQ(passes[0].status, record::PassStatus::complete);
  EXPECT_EQ(passes[1].status, record::PassStatus::voided);
  EXPECT_EQ(passes[1].void_reason, "voided by the conductor: gust");
  EXPECT_EQ(passes[2].status, record::PassStatus::complete);
  const auto ratings = r.ratings();
  ASSERT_EQ(ratings.size(), 1u);
  EXPECT_EQ(ratings[0].pass, passes[0].id);
  EXPECT_EQ(ratings[0].cooper_harper, 4);
  EXPECT_EQ(ratings[0].pio, 2);
  EXPECT_EQ(ratings[0].comment, "a comment");
}

}  // namespace
}  // namespace reckon::station
