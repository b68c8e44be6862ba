// The run-time loop's link objects against closed forms: TelemetryReceiver
// (newest sample by time stamp, stale frames, link lost after the timeout
// and recovery) and HorizonTracker (fixed / tracking / oracle horizon from
// LatencyEstimator, plus the buffered delay), driven as a real-time station
// drives them: arrivals as they come, a frame at 30 Hz.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "link/horizon_tracker.h"
#include "link/telemetry_receiver.h"

using namespace reckon::link;

namespace {
struct Pitch {
  double theta_rad = 0;
};
constexpr double kTel = 1.0 / 130, kFrame = 1.0 / 30;
}  // namespace

TEST(TelemetryReceiver, ConstantDelayShowsTheNewestSampleAndItsAge) {
  // Samples k at s_k = k/130 arrive at s_k + 0.11 s. The frame at t shows
  // the newest k with s_k + 0.11 <= t: age t - s_k in [0.11, 0.11 + 1/130).
  // Frames 0..3 (t <= 0.1 s) come before the first arrival: stale, waiting.
  const double D = 0.11;
  TelemetryReceiver<Pitch> rx;
  int k = 0;
  for (int j = 0; j <= 300; ++j) {
    const double t = j * kFrame;
    while (k * kTel + D <= t) {
      ASSERT_TRUE(rx.on_arrival(k * kTel, k * kTel + D, {0.01 * k}));
      ++k;
    }
    const auto f = rx.on_frame(t);
    if (j <= 3) {
      EXPECT_FALSE(f.fresh) << j;
      EXPECT_EQ(f.state, LinkState::waiting);
      EXPECT_FALSE(rx.has_sample());
      continue;
    }
    const int newest = k - 1;
    EXPECT_TRUE(f.fresh) << j;  // 130 Hz telemetry: every 30 Hz frame has a newer sample
    EXPECT_EQ(f.state, LinkState::alive);
    EXPECT_DOUBLE_EQ(rx.newest().theta_rad, 0.01 * newest);
    EXPECT_DOUBLE_EQ(rx.newest_stamp_s(), newest * kTel);
    EXPECT_NEAR(rx.age_s(t), t - newest * kTel, 1e-15);
    EXPECT_GE(rx.age_s(t), D - 1e-12);
    EXPECT_LT(rx.age_s(t), D + kTel);
  }
  EXPECT_EQ(rx.frames(), 301);
  EXPECT_EQ(rx.stale_frames(), 4);
  EXPECT_EQ(rx.losses(), 0);
}

TEST(TelemetryReceiver, SilenceLongerThanTheTimeoutIsLostAtTheRightFrameAndRecovers) {
  // Arrivals every 1/130 s until the sender stops at 2.01 s, again from 3.0 s.
  // The last arrival before the gap is at a = floor(2.01 * 130) / 130; the
  // link is lost at the first frame t_j = j/30 with t_j - a > 0.3 s and
  // alive again at the first frame after the first arrival at 3.0 s.
  TelemetryReceiver<Pitch> rx(0.3);
  const double a = std::floor(2.01 * 130) / 130;
  const int j_lost = static_cast<int>(std::floor((a + 0.3) * 30)) + 1;
  const int j_back = 90;  // t = 3.0 s: the arrival at 3.0 s is in by then
  int k = 0, first_lost = -1, first_back = -1;
  for (int j = 0; j <= 150; ++j) {
    const double t = j * kFrame;
    for (; k * kTel <= t + 1e-12; ++k) {
      const double s = k * kTel;
      if (s > 2.01 && s < 3.0 - 1e-12) continue;  // the silence
      rx.on_arrival(s, s, {s});
    }
    rx.on_frame(t);
    if (rx.lost() && first_lost < 0) first_lost = j;
    if (first_lost >= 0 && !rx.lost() && first_back < 0) first_back = j;
    if (first_lost >= 0 && rx.lost()) {
      EXPECT_DOUBLE_EQ(rx.newest().theta_rad, a) << "the last good sample is held while lost";
    }
  }
  EXPECT_EQ(j_lost, 70);
  EXPECT_EQ(first_lost, j_lost);  // 70: t = 2.333 s, 0.326 s after the last arrival at 2.0077 s
  EXPECT_EQ(first_back, j_back);
  EXPECT_EQ(rx.losses(), 1);
  EXPECT_EQ(rx.monitor().recoveries(), 1);
  // Stale: the frames after the one that got the last sample
  // (j = floor(30 a) + 1 = 61) up to the return (a fresh frame needs a newer sample).
  const int stale_expected = j_back - (static_cast<int>(std::floor(a * 30)) + 1) - 1;
  EXPECT_EQ(rx.stale_frames(), stale_expected);
}

TEST(TelemetryReceiver, OvertakenSamplesAreDiscardedByTimeStamp) {
  TelemetryReceiver<Pitch> rx;
  EXPECT_TRUE(rx.on_arrival(1.00, 1.20, {1.0}));
  EXPECT_TRUE(rx.on_arrival(1.02, 1.21, {2.0}));
  EXPECT_FALSE(rx.on_arrival(1.01, 1.22, {3.0}));  // sent earlier, overtaken on the link
  EXPECT_FALSE(rx.on_arrival(1.02, 1.23, {4.0}));  // a duplicate
  EXPECT_EQ(rx.overtaken(), 2);
  EXPECT_DOUBLE_EQ(rx.newest().theta_rad, 2.0);
  EXPECT_DOUBLE_EQ(rx.newest_rx_s(), 1.21);
  EXPECT_TRUE(rx.on_frame(1.25).fresh);
  EXPECT_FALSE(rx.on_frame(1.28).fresh);  // nothing newer since
  rx.reset();
  EXPECT_FALSE(rx.has_sample());
  EXPECT_EQ(rx.frames(), 0);
  EXPECT_THROW(TelemetryReceiver<Pitch>(0.0), reckon::InputError);
}

TEST(HorizonTracker, ConstantLatencyGivesTheDelayPlusTheBufferedFrames) {
  // A station's link: 250 ms measured beyond the known 33 ms; three buffered
  // 33.3 ms frames on top. Every measurement equal: the EWMA is exact from
  // the first, horizon = 0.25 + 0.1.
  HorizonOptions o;
  o.policy = HorizonPolicy::tracking;
  o.fixed_horizon_s = 0.2;
  o.known_latency_s = 0.033;
  o.buffered_delay_s = 3 * kFrame;
  HorizonTracker h(o);
  EXPECT_DOUBLE_EQ(h.horizon_s(), 0.2);  // the design horizon until a measurement
  for (int k = 0; k < 100; ++k) {
    const double stamp = k * kTel;
    h.on_latency((stamp + 0.283) - stamp);  // arrival - time stamp, at each sample
  }
  EXPECT_NEAR(h.horizon_s(), 0.25 + 0.1, 1e-15);
  EXPECT_NEAR(h.estimator().smoothed_s(), 0.25, 1e-15);
  EXPECT_EQ(h.estimator().count(), 100u);
  EXPECT_NEAR(h.estimator().jitter_s(), 0.0, 1e-15);
  h.reset();
  EXPECT_DOUBLE_EQ(h.horizon_s(), 0.2);
  EXPECT_EQ(h.estimator().count(), 0u);
}

TEST(HorizonTracker, TrackingFollowsAJumpWithTheEwmaClosedForm) {
  // Latency 100 ms, then 250 ms: after n samples of the new value the EWMA
  // (gain g = 1/16) is 0.25 - 0.15 (1 - g)^n.
  HorizonOptions o;
  o.policy = HorizonPolicy::tracking;
  HorizonTracker h(o);
  for (int k = 0; k < 50; ++k) h.on_latency(0.1);
  for (int n = 1; n <= 60; ++n) {
    h.on_latency(0.25);
    ASSERT_NEAR(h.horizon_s(), 0.25 - 0.15 * std::pow(15.0 / 16.0, n), 1e-12) << n;
  }
}

TEST(HorizonTracker, OracleTakesEachMeasurementFixedNone) {
  HorizonOptions o;
  o.policy = HorizonPolicy::oracle;
  o.known_latency_s = 0.033;
  o.offset_s = 0.183;
  HorizonTracker oracle(o);
  oracle.on_latency(0.133);
  EXPECT_NEAR(oracle.horizon_s(), 0.1 + 0.183, 1e-15);
  oracle.on_latency(0.433);
  EXPECT_NEAR(oracle.horizon_s(), 0.4 + 0.183, 1e-15);
  o.policy = HorizonPolicy::fixed;
  o.fixed_horizon_s = 0.25;
  HorizonTracker fixed(o);
  fixed.on_latency(0.9);
  EXPECT_DOUBLE_EQ(fixed.horizon_s(), 0.25);
  EXPECT_FALSE(fixed.follows_link());
  EXPECT_EQ(fixed.estimator().count(), 1u);  // still measured, for the record
  // Kept inside [0, max_horizon_s].
  o.policy = HorizonPolicy::oracle;
  o.offset_s = 0;
  o.max_horizon_s = 0.5;
  HorizonTracker clamped(o);
  EXPECT_DOUBLE_EQ(clamped.on_latency(0.9), 0.5);
  EXPECT_DOUBLE_EQ(clamped.on_latency(0.01), 0.0);
}

TEST(HorizonTracker, BadOptionsNameTheField) {
  auto field_of = [](HorizonOptions o) {
    try {
      HorizonTracker h(o);
    } catch (const reckon::InputError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  HorizonOptions o;
  o.gain = 0;
  EXPECT_EQ(field_of(o), "horizon.gain");
  o = {};
  o.fixed_horizon_s = 3;
  EXPECT_EQ(field_of(o), "horizon.fixed_horizon_s");
  o = {};
  o.buffered_delay_s = -0.1;
  EXPECT_EQ(field_of(o), "horizon.buffered_delay_s");
  EXPECT_EQ(to_string(horizon_policy_from_string("policy", "tracking")), "tracking");
  EXPECT_THROW(horizon_policy_from_string("policy", "psychic"), reckon::InputError);
}
