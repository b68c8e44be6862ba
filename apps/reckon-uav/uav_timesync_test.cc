// The real reckon-uav binary over loopback UDP: TIMESYNC requests from here
// are answered with ts1 echoed and this station as the target, and the
// offset ClockSync estimates from them maps ATTITUDE's time_boot_ms onto the
// local clock. Both processes read the same CLOCK_MONOTONIC, so the true
// offset is 0 and the estimate must be within its own bound, min_rtt / 2;
// the downlink latency it gives is loopback transit plus time_boot_ms's
// truncation to the millisecond.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "link/clock.h"
#include "link/clock_sync.h"
#include "link/frame.h"
#include "link/typed_messages.h"
#include "link/udp.h"
#include "uav_test_process.h"

using namespace reckon::link;

namespace {

using reckon::uav_test::Child;
using reckon::uav_test::free_port;
using reckon::uav_test::read_all;
using reckon::uav_test::spawn;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

TEST(ReckonUavTimeSync, AnswersRequestsAndTheOffsetMapsAttitudeStampsToLocalTime) {
  UdpSocket telemetry("telemetry", "127.0.0.1", 0);
  const std::uint16_t uav_port = free_port();
  const double run_s = 3.0;
  Child uav = spawn({RECKON_UAV_BINARY, "--port", std::to_string(uav_port), "--to",
                     "127.0.0.1:" + std::to_string(telemetry.local_port()), "--duration", std::to_string(run_s),
                     "--json"});
  ASSERT_GT(uav.pid, 0) << "could not start " << RECKON_UAV_BINARY;

  UdpSocket tx;  // requests leave from another socket, as MANUAL_CONTROL does
  const Endpoint to_uav = parse_endpoint("uav", "127.0.0.1:" + std::to_string(uav_port));
  ClockSyncOptions o;
  o.rate_hz = o.unsynced_rate_hz = 20.0;
  ClockSync sync(o);
  std::set<std::int64_t> sent_ts1;
  std::uint8_t seq = 0;
  auto send = [&](TimeSync t) {
    Message m = to_message(t);
    m.seq = seq++;
    m.sysid = 255;
    m.compid = 190;
    tx.send_to(to_uav, encode_frame(m));
  };

  FrameParser parser;
  Message in("HEARTBEAT");
  std::vector<std::uint8_t> buf(kMaxDatagramBytes);
  std::vector<double> latency_s;
  std::uint64_t replies = 0, bad_echo = 0, bad_target = 0, attitudes = 0;
  bool uav_up = false, sent_to_other = false;
  std::int64_t other_ts1 = 0;
  const double t0 = monotonic_s();
  // Send for 2.5 s, then listen until reckon-uav has stopped (run_s + margin).
  while (monotonic_s() - t0 < run_s + 0.7) {
    const double now = monotonic_s();
    if (uav_up && now - t0 < 2.5 && sync.due(now)) {
      TimeSync req = sync.make_request(monotonic_s());
      req.target_system = 1;  // reckon-uav's default sysid, autopilot component
      req.target_component = 1;
      sent_ts1.insert(req.ts1);
      send(req);
      if (!sent_to_other && sync.synced()) {
        // One request addressed to another system: reckon-uav must not answer it.
        other_ts1 = req.ts1 + 1;
        send(TimeSync{0, other_ts1, 7, 0});
        sent_to_other = true;
      }
    }
    telemetry.wait_readable(0.005);
    while (auto d = telemetry.receive(buf)) {
      parser.feed_datagram(d->bytes);
      while (parser.next(in)) {
        uav_up = true;
        if (in.def->id == 111) {
          const TimeSync r = to_timesync(in);
          ++replies;
          if (!sent_ts1.count(r.ts1) || r.tc1 == 0) ++bad_echo;
          if (r.target_system != 255 || r.target_component != 190 || in.sysid != 1) ++bad_target;
          sync.on_reply(r, d->rx_time_s);
        } else if (in.def->id == 30) {
          ++attitudes;
          if (sync.synced()) latency_s.push_back(d->rx_time_s - sync.boot_ms_to_local_s(to_attitude(in).time_boot_ms));
        }
      }
    }
  }
  const std::string out = read_all(uav.out_fd);
  int status = 0;
  waitpid(uav.pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "reckon-uav status " << status;
  const auto doc = nlohmann::json::parse(out);

  // Every answer echoes a ts1 we sent, targets us, and the one addressed to
  // system 7 went unanswered: reckon-uav's count equals the answers seen.
  ASSERT_TRUE(sent_to_other);
  EXPECT_GE(replies, 30u);  // 20 Hz for about 2.4 s
  EXPECT_EQ(bad_echo, 0u);
  EXPECT_EQ(bad_target, 0u);
  EXPECT_EQ(doc.at("timesync_answered").get<std::uint64_t>(), replies);
  EXPECT_EQ(sync.counts().accepted, replies);
  EXPECT_EQ(sync.counts().refused(), 0u);

  // One clock on both sides: the estimate is 0 within its bound.
  ASSERT_TRUE(sync.synced());
  const double rtt_min = sync.min_round_trip_s();
  EXPECT_GT(rtt_min, 0.0);
  EXPECT_LT(rtt_min, 0.010);
  EXPECT_LE(std::abs(sync.offset_s()), rtt_min / 2 + 1e-6) << "offset " << sync.offset_s();

  // The downlink latency of ATTITUDE: loopback transit (tens of us) plus
  // the stamp's truncation (0 to 1 ms), less the offset's error (at most
  // rtt_min / 2, either sign).
  ASSERT_GE(latency_s.size(), 200u) << attitudes << " ATTITUDE";
  const double lo = quantile(latency_s, 0.0), med = quantile(latency_s, 0.5), p95 = quantile(latency_s, 0.95);
  std::cout << "TIMESYNC over loopback: " << replies << " answers, offset " << sync.offset_s() * 1e6
            << " us, rtt min " << rtt_min * 1e6 << " us, smoothed " << sync.round_trip_s() * 1e6
            << " us; ATTITUDE latency min " << lo * 1e3 << " ms, median " << med * 1e3 << " ms, 95% "
            << p95 * 1e3 << " ms\n";
  EXPECT_GE(lo, -rtt_min / 2 - 1e-6);
  EXPECT_GT(med, 0.0);
  EXPECT_LT(med, 0.050);
  EXPECT_LT(p95, 0.050);
  const auto within = std::count_if(latency_s.begin(), latency_s.end(), [](double l) { return l >= 0 && l <= 0.050; });
  EXPECT_GE(static_cast<double>(within), 0.99 * static_cast<double>(latency_s.size()));
}
