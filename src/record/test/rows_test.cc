// validate(): every bad value is an InputError naming "struct.field".
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>

#include "common/error.h"
#include "record/rows.h"

namespace reckon::record {
namespace {

// The message must name the field (and so the struct), as the CLI prints it.
template <class F>
void expect_input_error(F&& f, const std::string& field, const std::string& value_regex) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_TRUE(std::regex_search(e.value(), std::regex(value_regex))) << e.what();
  }
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Rows, SampleRefusesNonFiniteAndNegative) {
  Sample s;
  s.t_s = 1.0;
  EXPECT_NO_THROW(s.validate());
  s.theta_T_deg = kNaN;
  expect_input_error([&] { s.validate(); }, "sample.theta_T_deg", "NaN");
  s.theta_T_deg = 0;
  s.theta_pred_display_deg = std::numeric_limits<double>::infinity();
  expect_input_error([&] { s.validate(); }, "sample.theta_pred_display_deg", "Inf");
  s.theta_pred_display_deg = 0;
  s.t_s = -0.01;
  expect_input_error([&] { s.validate(); }, "sample.t_s", "-0.01");
  s.t_s = 0;
  s.measured_latency_s = -1e-3;
  expect_input_error([&] { s.validate(); }, "sample.measured_latency_s", "-0.001");
  s.measured_latency_s = 0;
  s.render_us = kNaN;
  expect_input_error([&] { s.validate(); }, "sample.render_us", "NaN");
}

TEST(Rows, RatingScales) {
  Rating r{1, 10, 6, "", 0};
  EXPECT_NO_THROW(r.validate());
  r.cooper_harper = 11;
  expect_input_error([&] { r.validate(); }, "rating.cooper_harper", "^11$");
  r.cooper_harper = 0;
  expect_input_error([&] { r.validate(); }, "rating.cooper_harper", "^0$");
  r.cooper_harper = 1;
  r.pio = 7;
  expect_input_error([&] { r.validate(); }, "rating.pio", "^7$");
}

TEST(Rows, TestPointNumberIsWXYZ) {
  TestPoint p;
  p.number = 1214;  // Figure 5.10's point: objective 1, MOP 2, RP 1, 4th
  p.planned_order = 4;
  EXPECT_NO_THROW(p.validate());
  for (int bad : {999, 10000, 1014, 1204, 0}) {
    p.number = bad;
    expect_input_error([&] { p.validate(); }, "test_point.number", "^" + std::to_string(bad) + "$");
  }
  p.number = 1210;  // Z = 0 is allowed (e.g. a warm-up before the matrix)
  EXPECT_NO_THROW(p.validate());
  p.added_delay_s = -0.033;
  expect_input_error([&] { p.validate(); }, "test_point.added_delay_s", "-0.033");
  p.added_delay_s = 0.1;
  p.compensated_delay_s = -0.067;
  expect_input_error([&] { p.validate(); }, "test_point.compensated_delay_s", "-0.067");
  p.compensated_delay_s.reset();
  p.perturbation_json = "[1, 2]";
  expect_input_error([&] { p.validate(); }, "test_point.perturbation_json", "1, 2");
  p.perturbation_json = "{\"Cm_alpha\": -0.2}";
  p.planned_order = 0;
  expect_input_error([&] { p.validate(); }, "test_point.planned_order", "^0$");
}

TEST(Rows, MetricsDesiredInsideAdequate) {
  PassMetrics m{0.189, 2.0, 1.5, 40, 70};
  EXPECT_NO_THROW(m.validate());
  m.percent_desired = 80;  // more time inside 5 mil than inside 10 mil: impossible
  expect_input_error([&] { m.validate(); }, "pass.percent_desired", "^80$");
  m.percent_desired = 40;
  m.percent_adequate = 100.5;
  expect_input_error([&] { m.validate(); }, "pass.percent_adequate", "100.5");
  m.percent_adequate = 70;
  m.rmste_deg = kNaN;
  expect_input_error([&] { m.validate(); }, "pass.rmste_deg", "NaN");
}

TEST(Rows, SessionAndPilot) {
  Session s;
  s.seed = std::uint64_t{1} << 63;
  expect_input_error([&] { s.validate(); }, "session.seed", "9223372036854775808");
  s.seed = 42;
  s.settings_json = "not json";
  expect_input_error([&] { s.validate(); }, "session.settings_json", "not json");
  Pilot p{0, 10, PilotRole::pilot};
  expect_input_error([&] { p.validate(); }, "pilot.number", "^0$");
  p = {4, -65, PilotRole::flight_test_engineer};
  expect_input_error([&] { p.validate(); }, "pilot.experience_hours", "-65");
}

TEST(Rows, WordsRoundTrip) {
  for (Task t : {Task::t1A, Task::t1B, Task::t2A, Task::t2B})
    EXPECT_EQ(parse_task("task", std::string(to_string(t))), t);
  for (PassStatus s : {PassStatus::open, PassStatus::complete, PassStatus::incomplete, PassStatus::voided})
    EXPECT_EQ(parse_pass_status("status", std::string(to_string(s))), s);
  for (PointKind k :
       {PointKind::matrix, PointKind::warmup, PointKind::worst_case, PointKind::reset, PointKind::buildup,
        PointKind::identification})
    EXPECT_EQ(parse_point_kind("kind", std::string(to_string(k))), k);
  EXPECT_EQ(parse_pilot_role("role", "flight_test_engineer"), PilotRole::flight_test_engineer);
  expect_input_error([] { parse_task("test_point.task", "3A"); }, "test_point.task", "'3A'");
}

}  // namespace
}  // namespace reckon::record
