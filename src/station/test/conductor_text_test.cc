// station/conductor_text.h: what the conductor reads, line for line, and
// which rows are drawn amber or red. No display needed.
#include "station/conductor_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace reckon::station {
namespace {

// A pass in flight over a link that has just dropped.
ConductorView flying_view() {
  ConductorView v;
  v.configuration = {"neal-smith-2D", "127.0.0.1:14591", "lead-lag:0.1", "1A", 0.1, 30.0, ""};
  v.pass = {3, "TP 4", 12.34, 60.0, PassPhase::running};
  v.link.state = link::LinkState::lost;
  v.link.latency_s = 0.0852;
  v.link.clock_offset_s = -0.0031;
  v.link.round_trip_s = 0.1704;
  v.link.horizon_s = 0.1852;
  v.link.time_lost_s = 1.2;
  v.link.losses = 2;
  v.link.packets_received = 12345;
  v.link.garbage_dropped = 3;
  v.timing.frames = 1800;
  v.timing.missed_frames = 2;
  v.timing.estimator_predictor = {1.234, 1.1, 4.0};
  v.timing.render = {8123.4, 8000.0, 12000.6};
  v.stick = {"joystick", "Thrustmaster T.16000M", "joystick 0: Thrustmaster T.16000M (calibrated)", 0.1234, -0.01};
  v.recorder = {"/data/session-7.db", 1200, 30, 0, true, ""};
  v.score.rmste_deg = 0.4123;
  v.score.desired_percent = 62.5;
  v.score.adequate_percent = 88.04;
  v.warnings = {"stick unplugged: keyboard fallback", "no telemetry from 127.0.0.1:14591 for 5 s"};
  return v;
}

const PanelRow& row(const PanelText& t, const std::string& section, const std::string& label) {
  for (const auto& s : t.sections)
    if (s.title == section)
      for (const auto& r : s.rows)
        if (r.label == label) return r;
  ADD_FAILURE() << "no row " << section << " / " << label;
  static const PanelRow none;
  return none;
}

TEST(ConductorText, EveryLineOfAPassInFlightOverALostLink) {
  const std::vector<std::string> expected = {
      "warning: stick unplugged: keyboard fallback",
      "warning: no telemetry from 127.0.0.1:14591 for 5 s",
      "Configuration / aircraft: neal-smith-2D",
      "Configuration / source: uav 127.0.0.1:14591",
      "Configuration / compensator: lead-lag:0.1",
      "Configuration / task: 1A",
      "Configuration / added delay: 100.0 ms = 3.0 frames",
      "Configuration / display rate: 30 Hz",
      "Pass / pass: 3  TP 4",
      "Pass / state: RUNNING",
      "Pass / time: 12.3 / 60.0 s",
      "Link / state: LINK LOST",
      "Link / latency: 85.2 ms",
      "Link / clock offset: -3.1 ms",
      "Link / round trip: 170.4 ms",
      "Link / horizon: 185.2 ms",
      "Link / time lost: 1.20 s in 2 losses",
      "Link / packets: 12345 received, 3 garbage dropped",
      "Frame timing / frames: 1800",
      "Frame timing / missed frames: 2",
      "Frame timing / estimator+predictor: last 1.23  median 1.10  max 4.00 us",
      "Frame timing / render: last 8123  median 8000  max 12001 us",
      "Stick / source: joystick: Thrustmaster T.16000M",
      "Stick / status: joystick 0: Thrustmaster T.16000M (calibrated)",
      "Stick / x_s: +0.123",
      "Stick / trim: -0.010",
      "Recorder / database: /data/session-7.db",
      "Recorder / samples: 1200 committed, 30 queued, 0 dropped",
      "Recorder / writing: yes",
      "Recorder / last error: none",
      "Score / RMSTE: 0.412 deg",
      "Score / desired: 62.5 %",
      "Score / adequate: 88.0 %",
  };
  EXPECT_EQ(panel_lines(format_conductor_view(flying_view())), expected);
}

// A session's point heads the configuration; outside a session there is no such row.
TEST(ConductorText, ASessionsTestPointHeadsTheConfiguration) {
  ConductorView v = flying_view();
  EXPECT_NE(format_conductor_view(v).sections.at(0).rows.at(0).label, "test point");
  v.configuration.test_point = "1214 (matrix), RP1, item 7 of 11";
  const PanelText text = format_conductor_view(v);
  const PanelSection& c = text.sections.at(0);
  EXPECT_EQ(c.title, "Configuration");
  ASSERT_FALSE(c.rows.empty());
  EXPECT_EQ(c.rows[0].label, "test point");
  EXPECT_EQ(c.rows[0].value, "1214 (matrix), RP1, item 7 of 11");
}

TEST(ConductorText, LostLinkAndMissedFramesAreRedAndNothingElseIs) {
  const PanelText t = format_conductor_view(flying_view());
  EXPECT_EQ(row(t, "Link", "state").emphasis, Emphasis::alarm);
  EXPECT_EQ(row(t, "Frame timing", "missed frames").emphasis, Emphasis::alarm);
  EXPECT_EQ(row(t, "Link", "time lost").emphasis, Emphasis::caution);
  EXPECT_EQ(row(t, "Link", "packets").emphasis, Emphasis::caution);
  int alarms = 0;
  for (const auto& s : t.sections)
    for (const auto& r : s.rows) alarms += r.emphasis == Emphasis::alarm;
  EXPECT_EQ(alarms, 2);
}

TEST(ConductorText, AHealthyRecoveredLinkHasNoAlarm) {
  ConductorView v = flying_view();
  v.link.state = link::LinkState::alive;
  v.timing.missed_frames = 0;
  v.link.garbage_dropped = 0;
  v.link.losses = 0;
  const PanelText t = format_conductor_view(v);
  EXPECT_EQ(row(t, "Link", "state").value, "alive");
  EXPECT_EQ(row(t, "Link", "time lost").value, "1.20 s in 0 losses");
  for (const auto& s : t.sections)
    for (const auto& r : s.rows) EXPECT_EQ(r.emphasis, Emphasis::normal) << s.title << " / " << r.label;
}

TEST(ConductorText, InProcessBeforeTheFirstPass) {
  const PanelText t = format_conductor_view(ConductorView{});
  EXPECT_TRUE(t.warnings.empty());
  EXPECT_EQ(row(t, "Configuration", "source").value, "in-process");
  EXPECT_EQ(row(t, "Configuration", "compensator").value, "none");
  EXPECT_EQ(row(t, "Configuration", "added delay").value, "0.0 ms = 0.0 frames");
  EXPECT_EQ(row(t, "Pass", "pass").value, "--");
  EXPECT_EQ(row(t, "Pass", "state").value, "READY");
  EXPECT_EQ(row(t, "Pass", "state").emphasis, Emphasis::caution);
  EXPECT_EQ(row(t, "Link", "state").value, "in-process (no link)");
  EXPECT_EQ(row(t, "Link", "latency").value, "--");  // not measured yet
  EXPECT_EQ(row(t, "Link", "clock offset").value, "--");
  EXPECT_EQ(row(t, "Link", "time lost").value, "0.00 s in 0 losses");
  EXPECT_EQ(row(t, "Recorder", "database").value, "not recording");
  EXPECT_EQ(row(t, "Recorder", "database").emphasis, Emphasis::caution);
  EXPECT_EQ(row(t, "Recorder", "writing").emphasis, Emphasis::normal);  // nothing to write
  EXPECT_EQ(row(t, "Score", "RMSTE").value, "--");
  EXPECT_EQ(row(t, "Stick", "source").value, "--");
  const std::vector<std::string> titles = {"Configuration", "Pass", "Link", "Frame timing", "Stick", "Recorder", "Score"};
  ASSERT_EQ(t.sections.size(), titles.size());
  for (std::size_t i = 0; i < titles.size(); ++i) EXPECT_EQ(t.sections[i].title, titles[i]);
}

TEST(ConductorText, RecorderTroubleIsRed) {
  ConductorView v = flying_view();
  v.recorder.writing = false;
  v.recorder.dropped_samples = 17;
  v.recorder.last_error = "database or disk is full";
  v.warnings = {"database not writable: /data/session-7.db: database or disk is full"};
  const PanelText t = format_conductor_view(v);
  EXPECT_EQ(row(t, "Recorder", "samples").value, "1200 committed, 30 queued, 17 dropped");
  EXPECT_EQ(row(t, "Recorder", "samples").emphasis, Emphasis::alarm);
  EXPECT_EQ(row(t, "Recorder", "writing").value, "NO");
  EXPECT_EQ(row(t, "Recorder", "writing").emphasis, Emphasis::alarm);
  EXPECT_EQ(row(t, "Recorder", "last error").value, "database or disk is full");
  EXPECT_EQ(row(t, "Recorder", "last error").emphasis, Emphasis::alarm);
  EXPECT_EQ(panel_lines(t).front(), "warning: database not writable: /data/session-7.db: database or disk is full");
}

TEST(ConductorText, WaitingForTheVehicleAndAPausedPass) {
  ConductorView v = flying_view();
  v.link.state = link::LinkState::waiting;
  v.pass.phase = PassPhase::paused;
  const PanelText t = format_conductor_view(v);
  EXPECT_EQ(row(t, "Link", "state").value, "WAITING");
  EXPECT_EQ(row(t, "Link", "state").emphasis, Emphasis::caution);
  EXPECT_EQ(row(t, "Pass", "state").value, "PAUSED");
  EXPECT_EQ(row(t, "Pass", "state").emphasis, Emphasis::caution);
  v.pass.phase = PassPhase::finished;
  EXPECT_EQ(row(format_conductor_view(v), "Pass", "state").value, "FINISHED");
}

TEST(ConductorText, NonFiniteNumbersPrintAsDashes) {
  ConductorView v = flying_view();
  v.link.latency_s = std::nan("");
  v.link.horizon_s = INFINITY;
  v.timing.render.median_us = std::nan("");
  v.stick.x_s = std::nan("");
  v.score.rmste_deg = std::nan("");
  v.configuration.display_rate_hz = std::nan("");
  const PanelText t = format_conductor_view(v);
  EXPECT_EQ(row(t, "Link", "latency").value, "--");
  EXPECT_EQ(row(t, "Link", "horizon").value, "--");
  EXPECT_EQ(row(t, "Frame timing", "render").value, "last 8123  median --  max 12001 us");
  EXPECT_EQ(row(t, "Stick", "x_s").value, "--");
  EXPECT_EQ(row(t, "Score", "RMSTE").value, "--");
  EXPECT_EQ(row(t, "Configuration", "display rate").value, "--");
  EXPECT_EQ(row(t, "Configuration", "added delay").value, "100.0 ms");
}

}  // namespace
}  // namespace reckon::station
