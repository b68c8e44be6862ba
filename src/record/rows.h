#pragma once
// The rows of a session database (docs/record.md lists every column and its
// unit), as typed structs. Units follow the thesis's tables at this edge:
// angles in degrees, rates in deg/s, times and delays in seconds, frame
// timing in microseconds, wall-clock times in seconds since 1970-01-01 UTC.
// Each struct's validate() throws InputError naming "struct.field" and the
// value; nothing is clamped.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace reckon::record {

using SessionId = std::int64_t;
using PassId = std::int64_t;

enum class PilotRole { pilot, flight_test_engineer };
// The four 45 s halves of the MIL-STD-1797A discrete tracking tasks
// (Section 5.1.2).
enum class Task { t1A, t1B, t2A, t2B };
// open: being flown (or the station died during it, until resume marks it
// incomplete); complete: ended normally; incomplete: interrupted;
// voided: the conductor threw it out (to be re-flown).
enum class PassStatus { open, complete, incomplete, voided };
// Where a point sits in the conduct (Section 4.5.2.3): a point of the
// randomised matrix, the best-case warm-up, the worst-case look, a reset
// point injected by the conductor, a step of the delay build-up, or an
// identification input flown open loop with no pilot in the loop (issue 18
// item 2; thesis Appendix G.1), recorded but never rated.
enum class PointKind { matrix, warmup, worst_case, reset, buildup, identification };

// Wall-clock now, in seconds since 1970-01-01 UTC (what a time of 0 stamps).
double now_unix_s();

std::string_view to_string(PilotRole r);   // "pilot", "flight_test_engineer"
std::string_view to_string(Task t);        // "1A", "1B", "2A", "2B"
std::string_view to_string(PassStatus s);  // "open", "complete", "incomplete", "voided"
std::string_view to_string(PointKind k);   // "matrix", "warmup", "worst_case", "reset", "buildup", "identification"
// The inverses; throw InputError(field, 'text', ...) listing the accepted words.
PilotRole parse_pilot_role(const std::string& field, const std::string& text);
Task parse_task(const std::string& field, const std::string& text);
PassStatus parse_pass_status(const std::string& field, const std::string& text);
PointKind parse_point_kind(const std::string& field, const std::string& text);

struct Session {
  SessionId id = 0;                  // assigned by the database
  double started_unix_s = 0;         // 0: the recorder stamps the current time
  std::uint64_t seed = 0;            // the test-matrix randomisation seed, < 2^63
  std::string station_version;       // the station build that recorded it
  std::string settings_json = "{}";  // the station's settings, a JSON object
  std::string label;                 // free text, e.g. the session file's name
  void validate() const;
};

// A research pilot (Table D.1): number and experience only, no name.
struct Pilot {
  int number = 0;  // RP number, 1-9 (the Y digit of a test point number)
  double experience_hours = 0;
  PilotRole role = PilotRole::pilot;
  void validate() const;
};

struct TestPoint {
  // WXYZ (Section 5.5): W objective, X measure of performance, Y research
  // pilot, Z order; 1000-9999 with W, X, Y non-zero. 0 for the points the
  // thesis did not number (warm-up, worst case, reset; build-up steps past
  // 9): they have a label. Matrix points always have a number.
  int number = 0;
  // Unique in the session: the number as text, or e.g. "121R2" (objective 1,
  // MOP 2, RP 1, the second reset point); empty: the number as text.
  std::string label;
  int pilot_number = 0;               // the pilot it is planned for; 0: any
  double added_delay_s = 0;           // tau_d, on top of the baseline delay
  std::string compensation = "none";  // the compensator spec, "none" when off
  // Table D.5's tau_comp when the predictor compensates a delay other than
  // the added one; empty: the added delay.
  std::optional<double> compensated_delay_s;
  Task task = Task::t1A;
  int planned_order = 0;  // position in the pilot's planned order, >= 1
  PointKind kind = PointKind::matrix;
  std::string perturbation_json = "{}";  // e.g. Table D.4 {"Cm_alpha": -0.2}, a JSON object
  std::string effective_label() const { return label.empty() ? std::to_string(number) : label; }
  void validate() const;
};

// What the station hands over when a pass ends (computed by sim's metrics).
struct PassMetrics {
  double achieved_delay_s = 0;  // Table F.3's tau_d,true
  double rmste_deg = 0;         // eq. F.1
  double rmsde_deg = 0;         // eq. F.2
  double percent_desired = 0;   // of samples inside the desired band, 0-100
  double percent_adequate = 0;  // inside the adequate band, >= percent_desired
  void validate() const;
};

struct Pass {
  PassId id = 0;
  int test_point_number = 0;    // 0: an unnumbered point
  std::string test_point_label;  // the point's label (unique in the session)
  int pilot_number = 0;
  double start_unix_s = 0;
  std::optional<double> end_unix_s;
  PassStatus status = PassStatus::open;
  double planned_delay_s = 0;          // tau_d, copied from the test point
  std::optional<PassMetrics> metrics;  // set by end_pass
  std::string void_reason;
};

// One display frame. t_s is the pass clock (0 at begin_pass).
struct Sample {
  double t_s = 0;
  double theta_T_deg = 0;             // pitch task bars, theta_T
  double theta_D_deg = 0;             // delayed pitch the display shows, theta_D
  double theta_pred_deg = 0;          // predictor output, theta_pred
  double theta_pred_display_deg = 0;  // the steering bar after the washout (eq. 4.14-4.15)
  double stick = 0;                   // stick units (sim's), aft positive
  double elevator_deg = 0;
  double q_deg_s = 0;
  double alpha_deg = 0;
  double measured_latency_s = 0;  // the link latency in use this frame, >= 0
  double estimator_us = 0;        // predictor-and-estimator time this frame, >= 0
  double render_us = 0;           // render time this frame, >= 0
  bool missed_deadline = false;
  void validate() const;  // everything finite; t_s, latency and timings >= 0
};

// One raw telemetry arrival, as received.
struct TelemetryArrival {
  double arrival_t_s = 0;    // pass clock at arrival
  double sender_time_s = 0;  // the sender's own time stamp (ATTITUDE time_boot_ms / 1000)
  double alpha_deg = 0;
  double q_deg_s = 0;
  double theta_deg = 0;
  void validate() const;
};

struct Rating {
  PassId pass = 0;
  int cooper_harper = 0;  // 1-10 (Figure 2.6)
  int pio = 0;            // 1-6 (Figure 4.17)
  std::string comment;
  double rated_unix_s = 0;  // 0: the recorder stamps the current time
  void validate() const;
};

// A free-form conductor (or recorder) event.
struct Event {
  std::int64_t id = 0;
  std::optional<PassId> pass;
  double time_unix_s = 0;     // 0: the recorder stamps the current time
  std::optional<double> t_s;  // pass clock, when the event belongs to a pass
  std::string kind = "note";  // a short word: note, resume, dropped_samples, ...
  std::string text;
  void validate() const;
};

}  // namespace reckon::record
