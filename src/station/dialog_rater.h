#pragma once
// The pilot rates each pass at the station's windows (issue 14 item 3):
// conduct::PassRater over the RatingHandover. rate() runs on the loop
// thread between passes; it posts the pass to the display thread, whose
// PilotDisplay shows the rating dialog in the pilot's window and the result
// on the conductor's panel (RatingConversation), and waits for the verdict.
// It returns end_session, without waiting on, when `stop` (the pilot's
// window closed, the run stopped) or `interrupted` (SIGINT/SIGTERM) is set,
// or when the display has cancelled the hand-over.
#include <atomic>

#include "conduct/pass_rating.h"
#include "station/rating_handover.h"

namespace reckon::station {

class DialogRater : public conduct::PassRater {
 public:
  DialogRater(RatingHandover& handover, const std::atomic<bool>& stop, const std::atomic<bool>* interrupted = nullptr)
      : handover_(handover), stop_(stop), interrupted_(interrupted) {}
  // A rated verdict has passed check_cooper_harper and check_pio against
  // the answers the pilot gave (InputError otherwise: never returned).
  conduct::PassVerdict rate(const conduct::FlownPass& pass) override;

 private:
  RatingHandover& handover_;
  const std::atomic<bool>& stop_;
  const std::atomic<bool>* interrupted_;
};

}  // namespace reckon::station
