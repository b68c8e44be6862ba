#include "record/rows.h"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/error.h"

namespace reckon::record {
namespace {

template <class E, std::size_t N>
E parse_word(const std::string& field, const std::string& text, const std::array<E, N>& all) {
  std::string words;
  for (E e : all) {
    if (to_string(e) == text) return e;
    words += (words.empty() ? "" : ", ") + std::string(to_string(e));
  }
  throw InputError(field, "'" + text + "'", "expected one of " + words);
}

constexpr std::array kRoles{PilotRole::pilot, PilotRole::flight_test_engineer};
constexpr std::array kTasks{Task::t1A, Task::t1B, Task::t2A, Task::t2B};
constexpr std::array kStatuses{PassStatus::open, PassStatus::complete, PassStatus::incomplete, PassStatus::voided};
constexpr std::array kKinds{PointKind::matrix, PointKind::warmup, PointKind::worst_case, PointKind::reset,
                            PointKind::buildup, PointKind::identification};

void finite(const char* field, double v) {
  if (!std::isfinite(v)) throw InputError(field, format_number(v), "must be finite");
}
void non_negative(const char* field, double v) {
  if (!(v >= 0) || !std::isfinite(v)) throw InputError(field, format_number(v), "must be finite and >= 0");
}
void json_object(const char* field, const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(field, "'" + text.substr(0, 80) + "'", "must be a JSON object");
}
void wall_time(const char* field, double v) {
  // 0 means "stamp it now"; otherwise a plausible Unix time (after 1970).
  if (!(v >= 0) || !std::isfinite(v)) throw InputError(field, format_number(v), "must be a Unix time in s (>= 0)");
}

}  // namespace

double now_unix_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string_view to_string(PilotRole r) { return r == PilotRole::pilot ? "pilot" : "flight_test_engineer"; }
std::string_view to_string(Task t) {
  switch (t) {
    case Task::t1A: return "1A";
    case Task::t1B: return "1B";
    case Task::t2A: return "2A";
    case Task::t2B: return "2B";
  }
  return "?";
}
std::string_view to_string(PassStatus s) {
  switch (s) {
    case PassStatus::open: return "open";
    case PassStatus::complete: return "complete";
    case PassStatus::incomplete: return "incomplete";
    case PassStatus::voided: return "voided";
  }
  return "?";
}
std::string_view to_string(PointKind k) {
  switch (k) {
    case PointKind::matrix: return "matrix";
    case PointKind::warmup: return "warmup";
    case PointKind::worst_case: return "worst_case";
    case PointKind::reset: return "reset";
    case PointKind::buildup: return "buildup";
    case PointKind::identification: return "identification";
  }
  return "?";
}

PilotRole parse_pilot_role(const std::string& field, const std::string& text) {
  return parse_word(field, text, kRoles);
}
Task parse_task(const std::string& field, const std::string& text) { return parse_word(field, text, kTasks); }
PassStatus parse_pass_status(const std::string& field, const std::string& text) {
  return parse_word(field, text, kStatuses);
}
PointKind parse_point_kind(const std::string& field, const std::string& text) {
  return parse_word(field, text, kKinds);
}

void Session::validate() const {
  wall_time("session.started_unix_s", started_unix_s);
  if (seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    throw InputError("session.seed", std::to_string(seed), "must be below 2^63 (SQLite integers are signed 64-bit)");
  json_object("session.settings_json", settings_json);
}

void Pilot::validate() const {
  if (number < 1 || number > 9)
    throw InputError("pilot.number", std::to_string(number), "a research pilot number is 1-9 (the Y of WXYZ)");
  non_negative("pilot.experience_hours", experience_hours);
}

void TestPoint::validate() const {
  const int w = number / 1000, x = number / 100 % 10, y = number / 10 % 10;
  if (number == 0 && kind == PointKind::matrix)
    throw InputError("test_point.number", "0", "a matrix point needs its WXYZ number (0 only for the others)");
  if (number == 0 && label.empty())
    throw InputError("test_point.label", "''", "must name a point that has no number");
  if (number != 0 && (number < 1000 || number > 9999 || w == 0 || x == 0 || y == 0))
    throw InputError("test_point.number", std::to_string(number),
                     "must be WXYZ (objective, MOP, pilot, order): four digits, W, X and Y non-zero");
  if (pilot_number < 0 || pilot_number > 9)
    throw InputError("test_point.pilot_number", std::to_string(pilot_number), "must be a pilot number 1-9, or 0 (any)");
  non_negative("test_point.added_delay_s", added_delay_s);
  if (compensation.empty()) throw InputError("test_point.compensation", "''", "must name a spec, or 'none'");
  if (compensated_delay_s) non_negative("test_point.compensated_delay_s", *compensated_delay_s);
  if (planned_order < 1) throw InputError("test_point.planned_order", std::to_string(planned_order), "must be >= 1");
  json_object("test_point.perturbation_json", perturbation_json);
}

void PassMetrics::validate() const {
  non_negative("pass.achieved_delay_s", achieved_delay_s);
  non_negative("pass.rmste_deg", rmste_deg);
  non_negative("pass.rmsde_deg", rmsde_deg);
  if (!(percent_desired >= 0 && percent_desired <= 100))
    throw InputError("pass.percent_desired", format_number(percent_desired), "must lie in 0-100");
  if (!(percent_adequate >= 0 && percent_adequate <= 100))
    throw InputError("pass.percent_adequate", format_number(percent_adequate), "must lie in 0-100");
  // The desired band lies inside the adequate band.
  if (percent_desired > percent_adequate)
    throw InputError("pass.percent_desired", format_number(percent_desired),
                     "cannot exceed pass.percent_adequate = " + format_number(percent_adequate));
}

void Sample::validate() const {
  non_negative("sample.t_s", t_s);
  finite("sample.theta_T_deg", theta_T_deg);
  finite("sample.theta_D_deg", theta_D_deg);
  finite("sample.theta_pred_deg", theta_pred_deg);
  finite("sample.theta_pred_display_deg", theta_pred_display_deg);
  finite("sample.stick", stick);
  finite("sample.elevator_deg", elevator_deg);
  finite("sample.q_deg_s", q_deg_s);
  finite("sample.alpha_deg", alpha_deg);
  non_negative("sample.measured_latency_s", measured_latency_s);
  non_negative("sample.estimator_us", estimator_us);
  non_negative("sample.render_us", render_us);
}

void TelemetryArrival::validate() const {
  non_negative("telemetry.arrival_t_s", arrival_t_s);
  non_negative("telemetry.sender_time_s", sender_time_s);
  finite("telemetry.alpha_deg", alpha_deg);
  finite("telemetry.q_deg_s", q_deg_s);
  finite("telemetry.theta_deg", theta_deg);
}

void Rating::validate() const {
  if (cooper_harper < 1 || cooper_harper > 10)
    throw InputError("rating.cooper_harper", std::to_string(cooper_harper), "the Cooper-Harper scale is 1-10");
  if (pio < 1 || pio > 6) throw InputError("rating.pio", std::to_string(pio), "the PIO rating scale is 1-6");
  wall_time("rating.rated_unix_s", rated_unix_s);
}

void Event::validate() const {
  wall_time("event.time_unix_s", time_unix_s);
  if (t_s) non_negative("event.t_s", *t_s);
  if (kind.empty()) throw InputError("event.kind", "''", "must be a short word");
}

}  // namespace reckon::record
