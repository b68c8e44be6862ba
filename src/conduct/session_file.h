#pragma once
// A session file (issue 14 item 1): who flies, what, in which objectives, as
// the flight test's cards did (Sections 4.5.2-4.5.4, Appendix D). TOML;
// every key is documented in docs/conduct.md and shown in examples/sessions/.
// Delays are in ms (the thesis's tables' unit); an added delay is flown as
// whole display frames (33.33 ms at 30 Hz), so 33 and 33.33 are one frame.
//
//   [session]   label, seed (the randomisation seed, recorded), aircraft
//               (catalogue name) or aircraft_file, display_hz (30),
//               sigma_w_ft_s (0: no turbulence), duration_s (0: the task's)
//   [[pilot]]   number (1-9), experience_hours, role = "pilot" | "fte",
//               model = "crossover" | "neal-smith" | "ocm" (headless conduct),
//               crossover_rad_s (1.5; the crossover model's omega_c)
//   [[objective]] number (W, 1-9), name, compensator (spec | "none"), task
//               ("1A" | "1B" | "2A" | "2B" | "random"), passes (per point, 1),
//               warmup_ms (best case; absent: no warm-up), worst_case_ms
//               (absent: none), reset_step_ms (absent: no reset points),
//               random_reset_probability (0)
//     [objective.buildup]  mop (X), start_ms, step_ms (33.33), max_ms,
//               pior_limit (5), pilots_needed (3)
//     [[objective.identification]] kind ("doublet" | "3211"),
//               amplitude_deg (of elevator), pulse_s (0.5), start_s (1),
//               delay_ms (0), pilots = [1] (default: every pilot): an
//               identification input flown open loop, no pilot in the loop
//               (sim/identification_input.h), first in the objective,
//               labelled "W1-RP1-id1", recorded, never rated
//     [[objective.matrix]] mop (X), delays_ms = [...] (one point per delay
//               for each pilot), or [[objective.matrix.point]]: delay_ms,
//               compensator, task, compensated_delay_ms (Table D.5's
//               tau_comp), perturbation = {Cm_alpha = -0.2, ...} (Table D.4,
//               fractions), pilots = [1, 2] (default: every pilot)
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "record/rows.h"
#include "sim/identification_input.h"

namespace reckon::conduct {

struct SessionPilot {
  record::Pilot pilot;               // number, experience, role
  std::string model = "crossover";   // the pilot model headless conduct flies
  double crossover_rad_s = 1.5;      // the crossover model's omega_c: how tight the model pilot flies
};

// The task of a point: one of the four halves, or drawn at random (from the
// session's seed) when the plan is made.
struct TaskChoice {
  bool random = false;
  record::Task task = record::Task::t1A;
};

// A point of a matrix as the file gives it (before it is given to pilots).
struct MatrixPointSpec {
  double added_delay_ms = 0;
  std::optional<std::string> compensator;  // empty: the objective's
  std::optional<TaskChoice> task;          // empty: the objective's
  std::optional<double> compensated_delay_ms;
  std::map<std::string, double> perturbation;  // derivative -> fraction (-0.2 = -20 %)
  std::vector<int> pilots;                      // empty: every pilot
};

struct MatrixSpec {
  int mop = 2;  // X of WXYZ
  std::vector<MatrixPointSpec> points;
};

// An identification point (issue 18 item 2): the input, flown by every
// listed pilot's schedule (empty: every pilot) at an added delay.
struct IdentificationSpec {
  sim::InputDesign input;  // amplitude in rad of elevator
  double added_delay_ms = 0;
  std::vector<int> pilots;
};

struct BuildUpSpec {
  int mop = 1;
  double start_ms = 33.33, step_ms = 33.33, max_ms = 400;
  int pior_limit = 5;     // the pass that reaches this PIO rating ends the build-up
  int pilots_needed = 3;  // Section 4.5.2.3: the delay at which 3 of the 6 pilots gave PIOR >= 5
};

struct ObjectiveSpec {
  int number = 1;  // W of WXYZ
  std::string name;
  std::string compensator = "none";
  TaskChoice task;
  int passes = 1;
  std::optional<double> warmup_ms, worst_case_ms, reset_step_ms;
  double random_reset_probability = 0;
  std::optional<BuildUpSpec> buildup;
  std::vector<MatrixSpec> matrices;
  std::vector<IdentificationSpec> identification;
};

struct SessionSpec {
  std::string label;
  std::uint64_t seed = 1;
  std::string aircraft = "utility-uav";
  std::string aircraft_file;  // absolute, or relative to the session file
  int display_hz = 30;
  double sigma_w_ft_s = 0;
  double duration_s = 0;
  std::vector<SessionPilot> pilots;
  std::vector<ObjectiveSpec> objectives;
  std::string text;  // the file as read (recorded with the session; a resume must match it)
};

// InputError naming the field ("objective[2].matrix[1].point[3].delay_ms",
// "pilot[1].number", ...) and the value: unknown keys, unknown tasks or
// roles or models, negative delays, duplicate pilots or points, an empty
// pilot list, a matrix with more than 9 points for a pilot (Z is one digit).
SessionSpec parse_session(const std::string& text, const std::string& source = "session");
SessionSpec read_session_file(const std::string& path);

}  // namespace reckon::conduct
