#pragma once
// What the station does with a pass's verdict (issue 14 item 3), outside a
// session file: with a window, a database and no --no-rating, the pilot
// rates every pass that ended complete at the rating dialog (DialogRater);
// the verdict goes into the database and says what the loop flies next.
#include <atomic>
#include <memory>

#include "conduct/pass_rating.h"
#include "station/pilot_display.h"
#include "station/rating_handover.h"
#include "station/station_options.h"
#include "station/station_recording.h"
#include "station/station_run.h"

namespace reckon::station {

enum class AfterPass {
  next,   // rated, or not asked: the next pass
  refly,  // voided by the conductor: the same pass again
  stop,   // the conductor ended the session (or the run stopped while asking)
};

// The rating dialog's rater when the run has a display, a database and
// o.rating; null otherwise (headless, no --db, --no-rating). It tells
// `display` to serve `handover`; `stop` and `interrupted` end a wait.
std::unique_ptr<conduct::PassRater> make_dialog_rater(const StationOptions& o, PilotDisplay* display,
                                                      const StationRecording* recording, RatingHandover& handover,
                                                      const std::atomic<bool>& stop,
                                                      const std::atomic<bool>* interrupted);

// The pass as the rater sees it: the run's test point (from the recording
// plan) and what the pass measured. `attempt` counts the re-flies.
conduct::FlownPass flown_pass(const StationRecording& recording, const PassSummary& ps, int attempt);

// After record_pass_end: asks `rater` (none: next) about a pass that ended
// complete (not aborted, not diverged) and records the verdict: rated ->
// the ratings with the pass; void_and_refly -> the pass voided with the
// reason; end_session -> a note, and stop.
AfterPass rate_pass(conduct::PassRater* rater, StationRecording* recording, const PassSummary& ps, int attempt);

}  // namespace reckon::station
