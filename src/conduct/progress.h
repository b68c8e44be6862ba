#pragma once
// Where a session stands (issue 14 item 4): from the passes recorded in its
// database, which pass each pilot flies next. A point's pass counts once it
// is complete and rated (an identification point's once complete); voided and incomplete passes are flown again with
// the same run seed, so an interrupted session ends with the numbers an
// uninterrupted one gives. The build-up's next step follows from the PIO
// ratings of its steps so far.
#include <optional>
#include <string>
#include <vector>

#include "conduct/buildup.h"
#include "conduct/schedule.h"
#include "record/rows.h"

namespace reckon::conduct {

// One recorded pass, as progress reads it.
struct RecordedPass {
  std::string point_label;
  int pilot = 0;
  record::PassStatus status = record::PassStatus::complete;
  std::optional<int> pio, cooper_harper;  // its rating, if any
};

struct NextPass {
  PlannedPoint point;
  int item = 0;        // index into the pilot's schedule
  int pass_index = 1;  // 1..point.passes: the pass of this point (its run seed)
  int attempt = 1;     // 1 + the voided or incomplete passes of this pass before
  int buildup_step = 0;  // the build-up step (0: not a build-up)
};

// The pilot's next pass; empty when the pilot's schedule is done.
std::optional<NextPass> next_pass(const SessionSpec& s, const PilotSchedule& sched,
                                  const std::vector<RecordedPass>& passes);

// A pilot's build-up of one objective: the PIO ratings of its steps and its state.
struct PilotBuildUp {
  int pilot = 0, objective = 0;
  std::vector<int> pior_by_step;
  std::vector<double> delay_ms_by_step;
  BuildUpState state;
};
std::vector<PilotBuildUp> build_ups(const SessionSpec& s, const std::vector<PilotSchedule>& scheds,
                                    const std::vector<RecordedPass>& passes);

// The run seed of a pass: from the session seed, the pilot, the point's
// label and the pass index (not the attempt), so a re-flown pass repeats.
std::uint64_t pass_seed(std::uint64_t session_seed, int pilot, const std::string& label, int pass_index);

}  // namespace reckon::conduct
