// The station's recording (issue 13 item 6): a pass that diverged is voided
// with its frames kept; a restarted station resumes the same session.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "record/session_reader.h"
#include "station/station_recording.h"

namespace reckon::station {
namespace {

struct Temp {
  Temp() : dir(std::filesystem::temp_directory_path() / ("station-recording-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~Temp() { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

RecordingPlan plan(const std::string& db) {
  RecordingPlan p;
  p.db = db;
  p.session.seed = 7;
  p.pilot.number = 2;
  p.test_point.number = 1121;
  p.test_point.added_delay_s = 0.1;
  p.test_point.planned_order = 1;
  return p;
}

TEST(StationRecording, ADivergedPassIsVoidedWithItsFramesAndTheRestartAppends) {
  Temp t;
  const std::string db = (t.dir / "s.db").string();
  {
    StationRecording rec(plan(db));
    EXPECT_FALSE(rec.resumed());
    rec.begin_pass();
    DisplayFrame f;
    for (int k = 0; k < 30; ++k) {
      f.t_s = k / 30.0;
      f.theta_T_rad = 0.01 * k;
      ASSERT_TRUE(rec.record_frame(f, 5000.0, false));
    }
    record::PassMetrics m;
    m.achieved_delay_s = 0.1;
    m.rmste_deg = INFINITY;  // what sim's metrics give a diverged run
    m.rmsde_deg = 3.0;
    rec.finish_pass(m);
  }
  {
    StationRecording again(plan(db));  // the same pilot and point are not added twice
    EXPECT_TRUE(again.resumed());
    again.begin_pass();
    record::PassMetrics m;
    m.rmste_deg = 1.25;
    m.rmsde_deg = 1.0;
    again.finish_pass(m);
  }
  const record::SessionReader r(db);
  const auto passes = r.passes();
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].status, record::PassStatus::voided);
  EXPECT_NE(passes[0].void_reason.find("diverged"), std::string::npos) << passes[0].void_reason;
  EXPECT_EQ(r.samples(passes[0].id).size(), 30u);
  EXPECT_NEAR(r.samples(passes[0].id).back().theta_T_deg, 0.29 * 180.0 / M_PI, 1e-12);
  EXPECT_EQ(passes[1].status, record::PassStatus::complete);
  EXPECT_EQ(passes[1].metrics->rmste_deg, 1.25);
  EXPECT_EQ(r.pilots().size(), 1u);
  EXPECT_EQ(r.test_points().size(), 1u);
  EXPECT_EQ(r.sessions().size(), 1u);
}

}  // namespace
}  // namespace reckon::station
