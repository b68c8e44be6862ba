#pragma once
// Each pilot's planned order of test points (issue 14 item 1), as the flight
// test ordered them (Section 4.5.2.3, Tables D.2-D.5): per objective, the
// best-case warm-up, then the worst case, then the delay build-up (its
// steps depend on the ratings, so it is one item expanded as it is flown),
// (an objective's identification points come first, before the warm-up: a
// flight-test engineer's inputs, no pilot in the loop, never rated),
// then each matrix's points in an order drawn at random per pilot from the
// session's seed, with a best-case "reset" point injected before a point
// whose delay differs from the previous point's by more than reset_step_ms,
// and at random (probability random_reset_probability per gap) so that the
// pilot cannot infer the next delay from a reset.
//
// Numbers (Section 5.5): matrix and build-up points are WXYZ: W the
// objective, X the measure of performance, Y the research pilot, Z the order
// the pilot flies the point in that matrix (1-9), or the build-up step.
// Warm-up, worst-case, reset points (and build-up steps past 9) are
// unnumbered and labelled "W1-RP3-reset2" and so on.
//
// The same file and seed give the same schedule on every machine (sim's
// portable xoshiro256++ stream; std::shuffle is not portable across
// standard libraries).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "conduct/session_file.h"
#include "record/rows.h"

namespace reckon::conduct {

// A point as it is recorded and flown.
struct PlannedPoint {
  record::TestPoint point;                      // number, label, pilot, delay, spec, task, kind, ...
  int objective = 1;
  int passes = 1;
  std::map<std::string, double> perturbation;   // derivative -> fraction (also in point.perturbation_json)
  std::optional<sim::InputDesign> input;        // kind identification: the input flown open loop
};

struct ScheduleItem {
  enum class Kind { point, buildup };
  Kind kind = Kind::point;
  PlannedPoint point;   // kind point
  BuildUpSpec buildup;  // kind buildup: its steps come from build_up_step()
  int objective = 1;
  std::string compensator = "none";
  TaskChoice task;
  int order = 1;        // position in the pilot's schedule (1-based)
};

struct PilotSchedule {
  int pilot = 0;
  std::vector<ScheduleItem> items;
};

std::vector<PilotSchedule> plan_session(const SessionSpec& s);

// The point of build-up step `step` (1-based) of item `item` for `pilot`:
// delay start + (step - 1) x step_ms, numbered W X Y step while step <= 9.
// A random task is drawn from the session seed, the pilot, the objective and
// the step, so a resumed build-up flies the same tasks.
PlannedPoint build_up_step(const SessionSpec& s, const ScheduleItem& item, int pilot, int step);

// The spec with its compensated delay set (Table D.5's tau_comp), canonical;
// InputError(field, ...) for a spec that compensates no delay.
std::string with_compensated_delay(const std::string& spec_text, double delay_s, const std::string& field);

// The JSON of a perturbation map ({"Cm_alpha": -0.2}), as stored.
std::string perturbation_json(const std::map<std::string, double>& p);

}  // namespace reckon::conduct
