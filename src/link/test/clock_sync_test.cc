// ClockSync against closed forms: a simulated vehicle whose clock runs a
// known offset ahead of the station's, exchanges with chosen uplink and
// downlink delays. The offset error of one exchange is exactly
// (d_up - d_down) / 2; the minimum-round-trip pick must choose the exchange
// with the smallest d_up + d_down in the window.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "common/error.h"
#include "link/clock_sync.h"

using namespace reckon::link;

namespace {

constexpr double kOffset_s = 1234.5;  // vehicle clock minus station clock
// Wire stamps are whole ns: one exchange's offset is exact to the rounding
// of t_tx, tc1 and t_rx (1.5 ns) and rtt / 2 (0.5 ns).
constexpr double kNsTol = 2.5e-9;

struct Vehicle {
  double offset_s = kOffset_s;
  // The answer to a request that reached the vehicle at station time t_s.
  TimeSync answer(const TimeSync& request, double t_s) const {
    Message m = to_message(request);
    m.sysid = 255;  // the station
    m.compid = 190;
    return *answer_timesync(m, std::llround((t_s + offset_s) * 1e9), 1, 1);
  }
};

// One exchange sent at t_tx with uplink d_up and downlink d_down; returns
// whether the reply was accepted.
bool exchange(ClockSync& sync, const Vehicle& v, double t_tx, double d_up, double d_down) {
  const TimeSync req = sync.make_request(t_tx);
  return sync.on_reply(v.answer(req, t_tx + d_up), t_tx + d_up + d_down);
}

}  // namespace

TEST(ClockSync, SymmetricDelaysGiveTheOffsetExactly) {
  ClockSync sync;
  Vehicle v;
  EXPECT_FALSE(sync.synced());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(exchange(sync, v, 100.0 + 0.1 * i, 0.020, 0.020));
  EXPECT_FALSE(sync.synced());  // replies_to_sync = 4
  ASSERT_TRUE(exchange(sync, v, 100.3, 0.020, 0.020));
  ASSERT_TRUE(sync.synced());
  EXPECT_NEAR(sync.offset_s(), kOffset_s, 1e-6);
  EXPECT_NEAR(sync.offset_s(), kOffset_s, kNsTol);
  EXPECT_NEAR(sync.round_trip_s(), 0.040, kNsTol);
  EXPECT_NEAR(sync.min_round_trip_s(), 0.040, kNsTol);
  EXPECT_NEAR(sync.last_round_trip_s(), 0.040, kNsTol);
  // A vehicle stamp maps back to the station instant it was taken at.
  EXPECT_NEAR(sync.to_local_s(250.125 + kOffset_s), 250.125, 1e-9);
  EXPECT_EQ(sync.counts().accepted, 4u);
  EXPECT_EQ(sync.counts().refused(), 0u);
}

TEST(ClockSync, AsymmetricDelaysBiasTheOffsetByHalfTheirDifference) {
  // The limit of any two-way time transfer: d_up = 30 ms, d_down = 10 ms
  // look exactly like a vehicle clock 10 ms further ahead.
  for (const auto& [d_up, d_down] : {std::pair{0.030, 0.010}, std::pair{0.002, 0.150}, std::pair{0.0, 0.250}}) {
    ClockSync sync;
    Vehicle v;
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(exchange(sync, v, 50.0 + 0.1 * i, d_up, d_down));
    ASSERT_TRUE(sync.synced());
    EXPECT_NEAR(sync.offset_s() - kOffset_s, (d_up - d_down) / 2, kNsTol) << d_up << " " << d_down;
    EXPECT_NEAR(sync.round_trip_s(), d_up + d_down, kNsTol);
    // So a downlink latency measured through it is d_down + (d_up - d_down)/2
    // = rtt / 2: the half round trip, whatever the split.
    const double stamp_local = 60.0, rx = stamp_local + d_down;
    EXPECT_NEAR(rx - sync.to_local_s(stamp_local + kOffset_s), (d_up + d_down) / 2, 1e-8);
  }
}

TEST(ClockSync, MinimumRoundTripPicksTheLeastDelayedExchange) {
  // Base delays 5 ms up, 3 ms down, plus exponential queueing (mean 20 ms
  // up, 8 ms down): the estimate must be the offset of the exchange with
  // the smallest round trip among the last 16, with that exchange's error.
  std::mt19937_64 rng(42);
  std::exponential_distribution<double> jitter_up(1.0 / 0.020), jitter_down(1.0 / 0.008);
  ClockSync sync;
  Vehicle v;
  struct Ex {
    double rtt, asym_half;
  };
  std::vector<Ex> history;
  double t = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double d_up = 0.005 + jitter_up(rng), d_down = 0.003 + jitter_down(rng);
    ASSERT_TRUE(exchange(sync, v, t, d_up, d_down));
    history.push_back({d_up + d_down, (d_up - d_down) / 2});
    t += 0.5;
    if (!sync.synced()) continue;
    // The best of the window, computed here from the delays themselves.
    const std::size_t first = history.size() > 16 ? history.size() - 16 : 0;
    std::size_t best = first;
    for (std::size_t k = first; k < history.size(); ++k)
      if (history[k].rtt <= history[best].rtt) best = k;
    const double error = sync.offset_s() - kOffset_s;
    ASSERT_NEAR(error, history[best].asym_half, kNsTol) << "reply " << i;
    ASSERT_NEAR(sync.min_round_trip_s(), history[best].rtt, kNsTol);
    ASSERT_LE(std::abs(error), sync.min_round_trip_s() / 2 + kNsTol);  // |error| <= rtt/2
  }
  // The pick beats the typical exchange: its error is well below the mean
  // asymmetry (20 - 8) / 2 = 6 ms + the base 1 ms.
  EXPECT_LT(std::abs(sync.offset_s() - kOffset_s), 0.004);
}

TEST(ClockSync, SmoothedRoundTripFollowsAStepWithGainOneEighth) {
  ClockSync sync;
  Vehicle v;
  double t = 0.0;
  for (int i = 0; i < 4; ++i, t += 0.5) ASSERT_TRUE(exchange(sync, v, t, 0.010, 0.010));
  EXPECT_NEAR(sync.round_trip_s(), 0.020, kNsTol);
  // Round trip steps to 100 ms: srtt_k = 0.1 + (0.02 - 0.1) (7/8)^k.
  for (int k = 1; k <= 10; ++k, t += 0.5) {
    ASSERT_TRUE(exchange(sync, v, t, 0.050, 0.050));
    EXPECT_NEAR(sync.round_trip_s(), 0.100 - 0.080 * std::pow(7.0 / 8.0, k), 1e-8) << k;
    EXPECT_NEAR(sync.last_round_trip_s(), 0.100, kNsTol);
  }
  // The 20 ms exchanges stay the pick until they leave the 16-reply window.
  EXPECT_NEAR(sync.min_round_trip_s(), 0.020, kNsTol);
  for (int k = 0; k < 16; ++k, t += 0.5) ASSERT_TRUE(exchange(sync, v, t, 0.050, 0.050));
  EXPECT_NEAR(sync.min_round_trip_s(), 0.100, kNsTol);
}

TEST(ClockSync, GarbageRepliesAreRefusedAndCounted) {
  ClockSync sync;
  Vehicle v;
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(exchange(sync, v, 1.0 + 0.1 * i, 0.010, 0.010));
  const double before = sync.offset_s();

  const TimeSync req = sync.make_request(2.0);
  // A request (tc1 = 0) is not an answer.
  EXPECT_FALSE(sync.on_reply(TimeSync{0, req.ts1, 0, 0}, 2.02));
  // An echo of a time we never sent (another station's request, or noise).
  EXPECT_FALSE(sync.on_reply(TimeSync{5'000'000'000'000, req.ts1 + 1, 0, 0}, 2.02));
  // A reply that arrived before its request left.
  EXPECT_FALSE(sync.on_reply(v.answer(req, 2.0), 1.999));
  // tc1 - ts1 overflows int64.
  EXPECT_FALSE(sync.on_reply(TimeSync{std::numeric_limits<std::int64_t>::min(), req.ts1, 0, 0}, 2.02));
  // The real answer is still taken, once; its duplicate (a relay duplicating
  // datagrams) is refused.
  const TimeSync good = v.answer(req, 2.01);
  EXPECT_TRUE(sync.on_reply(good, 2.02));
  EXPECT_FALSE(sync.on_reply(good, 2.03));

  const ClockSyncCounts& c = sync.counts();
  EXPECT_EQ(c.not_a_reply, 1u);
  EXPECT_EQ(c.unmatched, 2u);
  EXPECT_EQ(c.negative_round_trip, 1u);
  EXPECT_EQ(c.out_of_range, 1u);
  EXPECT_EQ(c.refused(), 5u);
  EXPECT_EQ(c.accepted, 5u);
  EXPECT_EQ(c.requests, 5u);
  EXPECT_NEAR(sync.offset_s(), before, kNsTol);  // none of them moved the estimate
}

TEST(ClockSync, LostRepliesAgeOutOfTheOpenRequests) {
  ClockSyncOptions o;
  o.window = 4;
  o.replies_to_sync = 1;
  ClockSync sync(o);  // 2 * 4 + 16 = 24 open requests remembered
  Vehicle v;
  const TimeSync first = sync.make_request(0.0);
  std::vector<TimeSync> reqs;
  for (int i = 1; i <= 24; ++i) reqs.push_back(sync.make_request(0.01 * i));
  EXPECT_FALSE(sync.on_reply(v.answer(first, 0.5), 0.6));  // forgotten: 24 newer ones took its place
  EXPECT_EQ(sync.counts().unmatched, 1u);
  EXPECT_TRUE(sync.on_reply(v.answer(reqs.front(), 0.5), 0.6));  // the oldest still open
  EXPECT_TRUE(sync.on_reply(v.answer(reqs.back(), 0.5), 0.6));
}

TEST(ClockSync, RequestStampsAreDistinctAndInNanoseconds) {
  ClockSync sync;
  const TimeSync a = sync.make_request(12.345678901);
  const TimeSync b = sync.make_request(12.345678901);
  EXPECT_EQ(a.tc1, 0);
  EXPECT_EQ(a.ts1, 12345678901);
  EXPECT_EQ(b.ts1, a.ts1 + 1);  // one reply cannot name two requests
  EXPECT_EQ(a.target_system, 0);
}

TEST(ClockSync, PacesRequestsFasterUntilSynced) {
  ClockSync sync;  // 10 Hz until 4 replies, then 2 Hz
  Vehicle v;
  EXPECT_TRUE(sync.due(5.0));  // before the first request: at once
  for (int i = 0; i < 4; ++i) {
    const double t = 5.0 + 0.1 * i;
    if (i > 0) {
      EXPECT_FALSE(sync.due(t - 0.002)) << i;
      EXPECT_TRUE(sync.due(t + 1e-9)) << i;
    }
    ASSERT_TRUE(exchange(sync, v, t, 0.001, 0.001));
  }
  ASSERT_TRUE(sync.synced());
  const double last = 5.3;
  EXPECT_FALSE(sync.due(last + 0.45));
  EXPECT_TRUE(sync.due(last + 0.5 + 1e-9));
  EXPECT_EQ(sync.counts().requests, 4u);
}

TEST(ClockSync, TimeBootMsMapsThroughTheOffsetAcrossThe32BitWrap) {
  // The vehicle clock is 2^32 ms (49.7 days) minus 0.2 s at the sync, and
  // the sample is stamped 0.4 s later, after time_boot_ms wrapped to 104 ms.
  Vehicle v;
  v.offset_s = 4294967.296 - 0.2 - 1000.0;  // vehicle = station + offset; station at 1000 s
  ClockSync sync;
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(exchange(sync, v, 999.6 + 0.1 * i, 0.004, 0.004));
  ASSERT_TRUE(sync.synced());
  const std::uint32_t stamp = 104;  // vehicle 4294967.400 s, station 1000.304 s
  const double t_stamp = 4294967.400 - v.offset_s;
  EXPECT_NEAR(sync.boot_ms_to_local_s(stamp), t_stamp, 1e-8);
  // Downlink latency of a sample received 37 ms after it was stamped.
  EXPECT_NEAR((t_stamp + 0.037) - sync.boot_ms_to_local_s(stamp), 0.037, 1e-8);
  // A stamp from before the wrap still maps (no unwrap needed there).
  EXPECT_NEAR(sync.boot_ms_to_local_s(4294967000u), 4294967.000 - v.offset_s, 1e-8);
}

TEST(ClockSync, AVehicleClockStepRestartsTheWindow) {
  ClockSync sync;
  Vehicle v;
  double t = 0.0;
  for (int i = 0; i < 8; ++i, t += 0.5) ASSERT_TRUE(exchange(sync, v, t, 0.003, 0.003));
  ASSERT_NEAR(sync.offset_s(), kOffset_s, kNsTol);
  v.offset_s = -50.0;  // the vehicle rebooted: its clock restarted
  // The older 6 ms exchanges would otherwise keep the old offset for 16 replies.
  ASSERT_TRUE(exchange(sync, v, t, 0.010, 0.010));
  t += 0.5;
  EXPECT_EQ(sync.counts().clock_steps, 1u);
  EXPECT_FALSE(sync.synced());
  for (int i = 0; i < 3; ++i, t += 0.5) ASSERT_TRUE(exchange(sync, v, t, 0.010, 0.010));
  ASSERT_TRUE(sync.synced());
  EXPECT_NEAR(sync.offset_s(), -50.0, kNsTol);
  // Jitter far inside the bound is not a step.
  for (int i = 0; i < 10; ++i, t += 0.5) ASSERT_TRUE(exchange(sync, v, t, 0.010 + 0.02 * (i % 2), 0.010));
  EXPECT_EQ(sync.counts().clock_steps, 1u);
}

TEST(ClockSync, BadOptionsNameTheField) {
  auto message_of = [](ClockSyncOptions o) -> std::string {
    try {
      ClockSync s(o);
    } catch (const reckon::InputError& e) {
      return e.what();
    }
    return "";
  };
  ClockSyncOptions o;
  o.window = 0;
  EXPECT_NE(message_of(o).find("clock_sync.window = 0"), std::string::npos) << message_of(o);
  o = {};
  o.window = 2;  // replies_to_sync 4 > window 2
  EXPECT_NE(message_of(o).find("clock_sync.replies_to_sync = 4"), std::string::npos) << message_of(o);
  o = {};
  o.rate_hz = 0.0;
  EXPECT_NE(message_of(o).find("clock_sync.rate_hz = 0"), std::string::npos) << message_of(o);
  o = {};
  o.unsynced_rate_hz = std::nan("");
  EXPECT_NE(message_of(o).find("clock_sync.unsynced_rate_hz"), std::string::npos) << message_of(o);
  EXPECT_EQ(message_of(ClockSyncOptions{}), "");
}

TEST(TimeSyncAnswer, EchoesTs1AndTargetsTheRequester) {
  Message m = to_message(TimeSync{0, 777, 0, 0});
  m.sysid = 255;
  m.compid = 190;
  const auto ans = answer_timesync(m, 5'000'000'123, 1, 1);
  ASSERT_TRUE(ans.has_value());
  EXPECT_EQ(ans->tc1, 5'000'000'123);
  EXPECT_EQ(ans->ts1, 777);
  EXPECT_EQ(ans->target_system, 255);
  EXPECT_EQ(ans->target_component, 190);
  EXPECT_EQ(answer_timesync(m, 0, 1, 1)->tc1, 1);  // never 0, which reads as a request
  // Addressed to us (1/1) explicitly: answered; to system 2 or component 5: not.
  m = to_message(TimeSync{0, 778, 1, 1});
  EXPECT_TRUE(answer_timesync(m, 10, 1, 1).has_value());
  m = to_message(TimeSync{0, 779, 2, 0});
  EXPECT_FALSE(answer_timesync(m, 10, 1, 1).has_value());
  m = to_message(TimeSync{0, 780, 1, 5});
  EXPECT_FALSE(answer_timesync(m, 10, 1, 1).has_value());
  // Another responder's answer is not a request.
  m = to_message(TimeSync{42, 781, 255, 190});
  EXPECT_FALSE(answer_timesync(m, 10, 1, 1).has_value());
  EXPECT_THROW(answer_timesync(Message("HEARTBEAT"), 10, 1, 1), reckon::InputError);
}
