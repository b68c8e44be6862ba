#pragma once
// Who rates a pass (issue 14 items 3 and 6): the pilot at the station's
// rating dialog, or, headless, a model of the ratings (model_rating.h). The
// conduct loop asks after every pass that ended normally, between passes
// (never inside the real-time loop), and records the verdict with the pass.
#include <string>

#include "record/rows.h"
#include "sim/metrics.h"

namespace reckon::conduct {

// A pass as its rater sees it: the point flown (the conductor knows it; a
// window rater must not show it to the pilot) and what the pass measured.
struct FlownPass {
  std::string point_label;             // e.g. "1214", or "121R1" for a reset point
  record::PointKind kind = record::PointKind::matrix;
  double planned_delay_s = 0;          // added delay tau_d
  double achieved_delay_s = 0;
  std::string compensation = "none";   // compensate's spec, "none" when off
  record::Task task = record::Task::t1A;
  int pilot_number = 0;
  int attempt = 1;                     // 1, or more after a void and re-fly
  double rmste_deg = 0, rmsde_deg = 0, percent_desired = 0, percent_adequate = 0;
  bool pio = false;                    // sim's PIO flag (sim/metrics.h)
  bool diverged = false;               // |theta| passed 90 deg
  // The tracking error's oscillation (sim/metrics.h), for a rater that
  // reads it (the model ratings).
  sim::OscillationSummary oscillation;
};

struct PassVerdict {
  enum class Kind {
    rated,           // ratings below are stored with the pass
    void_and_refly,  // the conductor threw the pass out: it is voided and flown again
    end_session,     // the conductor stopped: the pass stays complete and unrated
  };
  Kind kind = Kind::rated;
  int cooper_harper = 0;  // 1-10 (Figure 2.6), from its decision tree
  int pio = 0;            // 1-6 (Figure 4.17)
  std::string comment;
  std::string void_reason;  // void_and_refly: why (recorded)
};

class PassRater {
 public:
  virtual ~PassRater() = default;
  virtual PassVerdict rate(const FlownPass& pass) = 0;
};

}  // namespace reckon::conduct
