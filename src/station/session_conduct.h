#pragma once
// reckon-station --session (issue 14): flies a whole session file's test
// conduct into its database. Each pilot's schedule (conduct/schedule.h) is
// flown in order, the pass after the last one the database holds complete
// and rated (conduct/progress.h): a station killed at any moment and
// restarted with the same session and database goes on where it stopped,
// flying the interrupted pass again with the same run seed. After every
// pass the rater rates it (headless: conduct::ModelRater; with a window:
// the pilot's rating dialog); a voided pass is flown again.
#include <nlohmann/json.hpp>

#include "station/station_options.h"
#include "station/station_run.h"

namespace reckon::station {

// Flies the session (o.session) into o.db: headless, the session's model
// pilots fly and conduct::ModelRater rates; with a window, a person flies
// each point and rates it at the rating dialog. InputError for a bad
// session file, a database recorded from another session file, options that
// a session sets itself.
StationSummary run_session(const StationOptions& o);

}  // namespace reckon::station
