// UDP on loopback, time stamps, latency/jitter estimates, dead-link detection.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>

#include "common/error.h"
#include "link/clock.h"
#include "link/frame.h"
#include "link/latency.h"
#include "link/link_monitor.h"
#include "link/relay.h"
#include "link/typed_messages.h"
#include "link/udp.h"

using namespace reckon::link;

TEST(Udp, NonBlockingLoopbackRoundTrip) {
  UdpSocket rx("port", "127.0.0.1", 0);
  UdpSocket tx;
  std::vector<std::uint8_t> buf(kMaxDatagramBytes);
  EXPECT_FALSE(rx.receive(buf).has_value());  // nothing waiting: returns at once
  const Endpoint to = parse_endpoint("to", "127.0.0.1:" + std::to_string(rx.local_port()));
  Attitude a;
  a.pitch = -0.25f;
  a.time_boot_ms = monotonic_ms32();
  const double t_send = monotonic_s();
  ASSERT_TRUE(tx.send_to(to, encode_frame(to_message(a))));
  ASSERT_TRUE(rx.wait_readable(1.0));
  auto d = rx.receive(buf);
  ASSERT_TRUE(d.has_value());
  EXPECT_GE(d->rx_time_s, t_send);
  EXPECT_LT(d->rx_time_s - t_send, 0.5);
  FrameParser p;
  p.feed_datagram(d->bytes);
  Message m("HEARTBEAT");
  ASSERT_TRUE(p.next(m));
  EXPECT_EQ(to_attitude(m).pitch, -0.25f);
}

TEST(Udp, ReceiveReadsIntoTheCallersBufferAndReportsTruncation) {
  UdpSocket rx("port", "127.0.0.1", 0);
  UdpSocket tx;
  const Endpoint to = parse_endpoint("to", "127.0.0.1:" + std::to_string(rx.local_port()));
  const std::vector<std::uint8_t> sent = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  std::array<std::uint8_t, 16> big{};
  std::array<std::uint8_t, 4> small{};
  ASSERT_TRUE(tx.send_to(to, sent));
  ASSERT_TRUE(rx.wait_readable(1.0));
  auto d = rx.receive(big);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->bytes.data(), big.data());  // no copy: the bytes are in the caller's buffer
  EXPECT_FALSE(d->truncated);
  EXPECT_EQ(std::vector<std::uint8_t>(d->bytes.begin(), d->bytes.end()), sent);
  ASSERT_TRUE(tx.send_to(to, sent));
  ASSERT_TRUE(rx.wait_readable(1.0));
  d = rx.receive(small);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->truncated);
  ASSERT_EQ(d->bytes.size(), 4u);
  EXPECT_EQ(d->bytes[3], 4);
}

TEST(Udp, BadEndpointsNameTheField) {
  EXPECT_THROW(parse_endpoint("--to", "127.0.0.1"), reckon::InputError);
  EXPECT_THROW(parse_endpoint("--to", "127.0.0.1:70000"), reckon::InputError);
  EXPECT_THROW(parse_endpoint("--to", "127.0.0.1:abc"), reckon::InputError);
  EXPECT_THROW(parse_port("--port", 1.5), reckon::InputError);
  EXPECT_THROW(parse_port("--port", 0), reckon::InputError);
  try {
    parse_endpoint("--forward", "localhost:0");
    FAIL();
  } catch (const reckon::InputError& e) {
    EXPECT_EQ(e.field(), "--forward");
  }
}

TEST(Clock, Ms32DifferenceWraps) {
  EXPECT_DOUBLE_EQ(ms32_difference_s(5u, 0xFFFFFFFFu), 0.006);
  EXPECT_DOUBLE_EQ(ms32_difference_s(1000u, 1250u), -0.25);
}

TEST(Latency, ConstantTransitHasZeroJitter) {
  LatencyEstimator e;
  for (int i = 0; i < 100; ++i) e.add(i * 0.01, i * 0.01 + 0.120);
  EXPECT_NEAR(e.smoothed_s(), 0.120, 1e-12);
  EXPECT_NEAR(e.jitter_s(), 0.0, 1e-12);
  EXPECT_NEAR(e.mean_s(), 0.120, 1e-12);
}

TEST(Latency, AlternatingTransitJitterTendsToTheStep) {
  // Transit alternates 100/140 ms: |D| = 40 ms each sample, so the RFC 3550
  // jitter J_n = 40 ms (1 - (15/16)^(n-1)) and the smoothed latency tends to
  // the mean 120 ms (within half the step times the gain).
  LatencyEstimator e;
  const int n = 400;
  for (int i = 0; i < n; ++i) e.add_transit(i % 2 ? 0.140 : 0.100);
  EXPECT_NEAR(e.jitter_s(), 0.040 * (1 - std::pow(15.0 / 16.0, n - 1)), 1e-12);
  EXPECT_NEAR(e.smoothed_s(), 0.120, 0.020 / 16 * 1.1);
  EXPECT_DOUBLE_EQ(e.min_s(), 0.100);
  EXPECT_DOUBLE_EQ(e.max_s(), 0.140);
  EXPECT_THROW(LatencyEstimator(0.0), reckon::InputError);
}

TEST(LinkMonitor, HoldsLastGoodSampleAndReportsLinkLost) {
  LinkMonitor<double> m(0.3);
  EXPECT_EQ(m.update(0.0), LinkState::waiting);
  m.on_sample(1.5, 1.0);
  EXPECT_EQ(m.update(1.29), LinkState::alive);
  EXPECT_EQ(m.update(1.31), LinkState::lost);
  EXPECT_EQ(to_string(m.state()), "link lost");
  ASSERT_TRUE(m.last_good().has_value());
  EXPECT_EQ(*m.last_good(), 1.5);  // held, not cleared
  m.on_sample(2.5, 2.0);
  EXPECT_EQ(m.update(2.0), LinkState::alive);
  EXPECT_EQ(m.losses(), 1);
  EXPECT_EQ(m.recoveries(), 1);
  EXPECT_THROW(LinkMonitor<double>(-1.0), reckon::InputError);
}

TEST(LinkMonitor, DeadUdpLinkDetectedWithinHalfASecond) {
  // A sender at 130 Hz stops; the receiver polls as a 100 Hz display would.
  UdpSocket rx("port", "127.0.0.1", 0);
  const Endpoint to = parse_endpoint("to", "127.0.0.1:" + std::to_string(rx.local_port()));
  std::atomic<double> stopped_at{0.0};
  std::thread sender([&] {
    UdpSocket tx;
    Attitude a;
    const double t0 = monotonic_s();
    for (int i = 0; i < 65; ++i) {
      a.time_boot_ms = monotonic_ms32();
      tx.send_to(to, encode_frame(to_message(a)));
      sleep_until_s(t0 + (i + 1) / 130.0);
    }
    stopped_at = monotonic_s();
  });
  LinkMonitor<Attitude> mon;
  std::vector<std::uint8_t> buf(kMaxDatagramBytes);
  FrameParser parser;
  Message m("ATTITUDE");
  double lost_at = 0.0;
  const double deadline = monotonic_s() + 5.0;
  while (monotonic_s() < deadline) {
    rx.wait_readable(0.01);
    while (auto d = rx.receive(buf)) {
      parser.feed_datagram(d->bytes);
      while (parser.next(m)) mon.on_sample(to_attitude(m), d->rx_time_s);
    }
    if (mon.update(monotonic_s()) == LinkState::lost) {
      lost_at = monotonic_s();
      break;
    }
  }
  sender.join();
  ASSERT_GT(lost_at, 0.0) << "link loss never detected";
  EXPECT_LT(lost_at - stopped_at.load(), 0.5);
  EXPECT_GT(lost_at - stopped_at.load(), 0.2);  // not before the 0.3 s timeout (minus send spacing)
}

TEST(Relay, AddsTheConfiguredDelayOverRealUdp) {
  // Wall-clock test on a shared machine: the relay runs until told to stop
  // (not for a fixed duration that load could cut short), and probes are sent
  // until one comes through, so the measured frames never race its start.
  UdpSocket sink("port", "127.0.0.1", 0);
  UdpSocket probe("port", "127.0.0.1", 0);
  const std::uint16_t relay_port = probe.local_port();
  probe = UdpSocket();  // free the port for the relay (a brief race, fine on loopback)
  RelayConfig cfg;
  cfg.listen_port = relay_port;
  cfg.forward = parse_endpoint("forward", "127.0.0.1:" + std::to_string(sink.local_port()));
  cfg.up.delay = DelayProfile::fixed(0.150);
  std::atomic<bool> stop{false};
  RelayStats stats;
  std::thread relay([&] { stats = run_relay(cfg, &stop); });
  UdpSocket tx;
  const Endpoint to = parse_endpoint("to", "127.0.0.1:" + std::to_string(relay_port));
  LatencyEstimator lat;
  std::vector<std::uint8_t> buf(kMaxDatagramBytes);
  FrameParser parser;
  Message m("ATTITUDE");
  auto send = [&](float pitch) {
    Attitude a;
    a.time_boot_ms = monotonic_ms32();
    a.pitch = pitch;
    tx.send_to(to, encode_frame(to_message(a)));
  };
  int probes_sent = 0, probes_seen = 0;
  auto drain = [&] {
    while (auto d = sink.receive(buf)) {
      parser.feed_datagram(d->bytes);
      while (parser.next(m)) {
        const Attitude a = to_attitude(m);
        if (a.pitch < 0) ++probes_seen;
        else lat.add(1e-3 * a.time_boot_ms, d->rx_time_s);
      }
    }
  };
  for (const double give_up = monotonic_s() + 10.0; probes_seen == 0 && monotonic_s() < give_up;) {
    send(-1.0f);
    ++probes_sent;
    sink.wait_readable(0.05);
    drain();
  }
  ASSERT_GT(probes_seen, 0) << "the relay never forwarded a probe";
  for (const double settle = monotonic_s() + 0.3; monotonic_s() < settle;) {  // probes still in flight
    sink.wait_readable(0.05);
    drain();
  }
  for (int i = 0; i < 20; ++i) {
    send(static_cast<float>(i));
    sleep_until_s(monotonic_s() + 0.02);
    drain();
  }
  for (const double give_up = monotonic_s() + 5.0; lat.count() < 20 && monotonic_s() < give_up;) {
    sink.wait_readable(0.05);
    drain();
  }
  stop = true;
  relay.join();
  EXPECT_EQ(lat.count(), 20u);
  // Probes sent before the relay bound its port are lost to the OS; every
  // datagram the relay took in must have been delivered (no loss configured).
  EXPECT_EQ(stats.up.delivered, stats.up.pushed);
  EXPECT_GE(stats.up.delivered, static_cast<std::uint64_t>(20 + probes_seen));
  EXPECT_LE(stats.up.pushed, static_cast<std::uint64_t>(20 + probes_sent));
  // time_boot_ms has 1 ms resolution; the relay polls with 1 ms granularity.
  // The lower bound is the one that shows the delay is applied; the upper
  // ones allow scheduling delays on a loaded two-core machine.
  EXPECT_GT(lat.min_s(), 0.148);
  EXPECT_LT(lat.mean_s(), 0.200);
  EXPECT_LT(lat.max_s(), 0.300);
}
