// A pass written to a session database through record's SessionRecorder
// frame by frame as the station writes it (station_recording.cc: each sim
// FrameRecord a Sample), read back as flight data and identified.
#include "identify/session_flight_data.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "identify/output_error.h"
#include "record/session_recorder.h"
#include "sim/engine.h"
#include "sim/experiment.h"

namespace reckon::identify {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct StationLikeRecorder : sim::RunObserver {
  record::SessionRecorder* recorder = nullptr;
  record::PassId pass = 0;
  void on_frame(const sim::FrameRecord& f) override {
    record::Sample s;
    s.t_s = f.t_s;
    s.theta_T_deg = f.theta_T_rad * kDeg;
    s.theta_D_deg = f.theta_D_rad * kDeg;
    s.theta_pred_deg = f.theta_pred_rad * kDeg;
    s.theta_pred_display_deg = f.theta_shown_rad * kDeg;
    s.stick = f.stick;
    s.elevator_deg = f.elevator_rad * kDeg;
    s.q_deg_s = f.q_D_rad_s * kDeg;
    s.alpha_deg = f.alpha_D_rad * kDeg;
    ASSERT_TRUE(recorder->record_sample(pass, s));
  }
};

class SessionFlightData : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("reckon-identify-db-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    db_ = (dir_ / "session.db").string();
    const sim::Experiment e = sim::parse_experiment(
        "name = \"pass\"\naircraft = \"utility-uav\"\nduration_s = 20\n"
        "[pilot]\nmodel = \"crossover\"\nomega_c_rad_s = 1.5\ndelay_s = 0.25\nneuromuscular_s = 0.1\n"
        "[task]\nname = \"mil1797a-1a\"\n",
        dir_);
    downlink_s_ = e.config.delays.downlink_s;
    record::SessionRecorder rec(db_);
    rec.begin_session({});
    rec.add_pilot({1, 100, record::PilotRole::pilot});
    record::TestPoint point;
    point.number = 1111;
    point.planned_order = 1;
    rec.add_test_point(point);
    StationLikeRecorder obs;
    obs.recorder = &rec;
    obs.pass = pass_ = rec.begin_pass(1111, 1);
    sim::Simulation s(e.config);
    s.run(1, nullptr, &obs);
    rec.end_pass(pass_, {});
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string db_;
  record::PassId pass_ = 0;
  double downlink_s_ = 0;
};

TEST_F(SessionFlightData, APassIdentifiesTheAircraftItFlew) {
  const FlightData d = load_flight_data_from_session(db_, pass_);
  EXPECT_NEAR(d.dt_s(), 1.0 / 30.0, 1e-12);  // one row per display frame
  EXPECT_EQ(d.t_s.size(), 20u * 30u + 1u);
  EXPECT_TRUE(d.has_theta());
  EXPECT_FALSE(d.has_nz());
  const airframe::Aircraft ac = airframe::load_catalogue_aircraft("utility-uav");
  airframe::Aircraft start = ac;
  start.stability_derivatives->Cm_q *= 0.7;
  start.stability_derivatives->Cm_delta_e *= 1.2;
  start.stability_derivatives->CL_alpha *= 1.2;
  OutputErrorOptions o;
  o.estimate = parse_parameter_list("default,input_delay");
  const OutputErrorResult r = estimate_output_error(start, d, o);
  ASSERT_TRUE(r.converged);
  const auto& t = *ac.stability_derivatives;
  // The frames hold the elevator over 1/30 s, the plant moved it at 120 Hz:
  // a model error of the sampling, not noise, so a few percent, not exact.
  EXPECT_NEAR(r.derivatives.Cm_delta_e, t.Cm_delta_e, 0.03 * std::abs(t.Cm_delta_e));
  EXPECT_NEAR(r.derivatives.Cm_q, t.Cm_q, 0.05 * std::abs(t.Cm_q));
  EXPECT_NEAR(r.derivatives.CL_alpha, t.CL_alpha, 0.05 * std::abs(t.CL_alpha));
  // The responses are the downlink delay older than the elevator.
  EXPECT_NEAR(r.input_delay_s, downlink_s_, 1.0 / 30.0);
}

TEST_F(SessionFlightData, AnUnknownPassIsNamed) {
  try {
    load_flight_data_from_session(db_, pass_ + 5);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pass");
  }
}

}  // namespace
}  // namespace reckon::identify
