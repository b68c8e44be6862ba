// The engine driven through a RunObserver (the station's face of
// Simulation::run, issue 13): an observer that changes nothing changes no
// bit; frames, telemetry and the stick are the run's own.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "airframe/catalogue.h"
#include "sim/engine.h"
#include "sim/experiment.h"

namespace reckon::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

LoopConfig loop(const std::string& spec) {
  LoopConfig c;
  c.aircraft = airframe::load_catalogue_aircraft("utility-uav");
  c.pilot.kind = PilotKind::neal_smith;
  c.pilot.gain = 1.0;
  c.pilot.lead_s = 0.3;
  c.pilot.delay_s = 0.25;
  c.task = load_named_task("mil1797a-1a");
  c.duration_s = 12;
  c.turbulence.kind = TurbulenceKind::von_karman_5_1;
  c.turbulence.sigma_w_m_s = 0.5;
  c.plant.noise_theta_rad = 0.05 * kDeg;
  c.delays.additional_s = 0.1;
  if (!spec.empty()) c.compensator = make_compensator_hook(spec, c.aircraft, {});
  return c;
}

struct Recorder : RunObserver {
  std::vector<FrameRecord> frames;
  std::vector<double> telemetry_t;
  int events = 0;
  bool before_events(double) override {
    ++events;
    return true;
  }
  void on_frame(const FrameRecord& f) override { frames.push_back(f); }
  void on_telemetry(double t, double, double, double) override { telemetry_t.push_back(t); }
};

TEST(RunObserver, AnObserverThatChangesNothingChangesNoBit) {
  for (const std::string spec : {"", "kalman", "predictor:washout=2"}) {
    Simulation a(loop(spec)), b(loop(spec));
    const RunResult plain = a.run(42);
    Recorder rec;
    const RunResult observed = b.run(42, nullptr, &rec);
    EXPECT_EQ(plain.metrics.rmste_rad, observed.metrics.rmste_rad) << spec;
    EXPECT_EQ(plain.metrics.rmsde_rad, observed.metrics.rmsde_rad) << spec;
    EXPECT_EQ(plain.metrics.pct_desired, observed.metrics.pct_desired) << spec;
    EXPECT_EQ(plain.metrics.samples, observed.metrics.samples) << spec;
  }
}

TEST(RunObserver, FramesAndTelemetryAreTheRunsOwn) {
  Simulation sim(loop("kalman"));
  Recorder rec;
  TimeHistory h;
  sim.run(7, &h, &rec);
  // 12 s at 30 Hz, both ends; telemetry at 130 Hz up to the last stick sample.
  ASSERT_EQ(rec.frames.size(), 12u * 30 + 1);
  EXPECT_EQ(rec.telemetry_t.size(), 12u * 130 + 1);
  for (std::size_t j = 0; j < rec.frames.size(); ++j) {
    const FrameRecord& f = rec.frames[j];
    EXPECT_NEAR(f.t_s, static_cast<double>(j) / 30, 1e-12);
    // The frame at t = j/30 is drawn before the stick sample k = 4j of that
    // tick, which then holds the frame's pitch and shown pitch.
    const std::size_t k = 4 * j;
    if (k >= h.t.size()) break;
    EXPECT_EQ(f.theta_D_rad, h.theta_D[k]) << j;
    EXPECT_EQ(f.theta_shown_rad, h.theta_shown[k]) << j;
    if (k > 0) {
      EXPECT_EQ(f.stick, h.stick[k - 1]) << j;  // the stick held before this tick
    }
    EXPECT_NEAR(f.horizon_s, sim.rmste_shift_s(), 1e-15);
    EXPECT_GE(f.compensator_s, 0.0);
  }
  // 3 frames of 33.3 ms: the data are downlink + 100 ms old.
  EXPECT_NEAR(rec.frames.back().data_age_s, sim.config().delays.downlink_s + 0.1, 1e-12);
}

struct StopAt : RunObserver {
  double stop_s;
  explicit StopAt(double s) : stop_s(s) {}
  bool before_events(double t) override { return t <= stop_s + 1e-12; }
};

TEST(RunObserver, EndingTheRunEarlyScoresTheSamplesFlown) {
  Simulation sim(loop(""));
  StopAt stop(2.0);
  const RunResult r = sim.run(1, nullptr, &stop);
  EXPECT_EQ(r.metrics.samples, 2 * 120 + 1);
  EXPECT_TRUE(std::isfinite(r.metrics.rmste_rad));
}

struct HandsOff : RunObserver {
  double stick(double, double) override { return 0.0; }
};

TEST(RunObserver, ThePersonsStickReplacesThePilotModels) {
  LoopConfig c = loop("");
  c.turbulence.kind = TurbulenceKind::none;
  c.plant.noise_theta_rad = 0;
  Simulation sim(c);
  HandsOff off;
  TimeHistory h;
  sim.run(1, &h, &off);
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    ASSERT_EQ(h.stick[k], 0.0) << k;
    ASSERT_EQ(h.theta[k], 0.0) << k;  // nothing moves the aircraft
  }
}

}  // namespace
}  // namespace reckon::sim
