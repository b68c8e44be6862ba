// reckon-uav --input over loopback UDP (issue 18 item 2): the vehicle flies
// the identification input itself, in place of the received stick (a stick
// is sent here and must be ignored), and the pitch its ATTITUDE messages
// carry is sim's Plant (the aircraft every simulation flies) flying the same
// input at the same rate, with the same limit and dead zone. The input is
// timed on the vehicle's step clock, so the match is sample for sample;
// ATTITUDE's pitch is a float, hence the tolerance.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "airframe/catalogue.h"
#include "link/clock.h"
#include "link/frame.h"
#include "link/typed_messages.h"
#include "link/udp.h"
#include "sim/identification_input.h"
#include "sim/plant.h"
#include "uav_test_process.h"

using namespace reckon;
using namespace reckon::link;

namespace {

using reckon::uav_test::Child;
using reckon::uav_test::free_port;
using reckon::uav_test::read_all;
using reckon::uav_test::spawn;

}  // namespace

TEST(ReckonUavInput, ReceivedPitchIsSimFlyingTheSameDoublet) {
  const std::string spec = "doublet:amplitude_deg=3,pulse_s=0.4,start_s=0.3";
  const double rate_hz = 130, run_s = 2.0;
  UdpSocket telemetry("telemetry", "127.0.0.1", 0);
  const std::uint16_t uav_port = free_port();
  Child uav = spawn({RECKON_UAV_BINARY, "--port", std::to_string(uav_port), "--to",
                     "127.0.0.1:" + std::to_string(telemetry.local_port()), "--duration", std::to_string(run_s),
                     "--noise-deg", "0", "--rate-noise-deg-s", "0", "--input", spec, "--json"});
  ASSERT_GT(uav.pid, 0) << "could not start " << RECKON_UAV_BINARY;

  // A full forward stick, sent throughout: --input must fly in its place.
  UdpSocket tx;
  const Endpoint to_uav = parse_endpoint("uav", "127.0.0.1:" + std::to_string(uav_port));
  ManualControl mc;
  mc.x = 1000;
  FrameParser parser;
  Message in("HEARTBEAT");
  std::vector<std::uint8_t> buf(kMaxDatagramBytes);
  std::vector<double> pitch;
  const double t0 = monotonic_s();
  double next_stick = t0;
  while (monotonic_s() - t0 < run_s + 0.7) {
    if (monotonic_s() >= next_stick) {
      tx.send_to(to_uav, encode_frame(to_message(mc)));
      next_stick += 0.02;
    }
    telemetry.wait_readable(0.005);
    while (auto d = telemetry.receive(buf)) {
      parser.feed_datagram(d->bytes);
      while (parser.next(in))
        if (in.def->id == 30) pitch.push_back(to_attitude(in).pitch);
    }
  }
  const std::string out = read_all(uav.out_fd);
  int status = 0;
  waitpid(uav.pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "reckon-uav status " << status;
  const auto doc = nlohmann::json::parse(out);
  EXPECT_EQ(doc.at("input").get<std::string>(), spec);
  EXPECT_GT(doc.at("manual_control_received").get<int>(), 50);
  const auto steps = doc.at("steps").get<std::size_t>();
  ASSERT_EQ(pitch.size(), steps) << "ATTITUDE lost on loopback";
  ASSERT_GT(steps, static_cast<std::size_t>(1.5 * rate_hz));  // past the doublet's end (1.1 s)

  // sim's Plant flying the input: ATTITUDE k is the pitch after step k + 1.
  const airframe::Aircraft ac = airframe::load_catalogue_aircraft("utility-uav");
  const sim::InputDesign input = sim::parse_identification_input(spec, "--input");
  sim::Plant plant(ac, sim::PlantOptions{}, 1.0 / rate_hz, {1});
  plant.reset();
  const int step = plant.prepared_index(1);
  double peak = 0;
  std::vector<double> want;
  for (std::size_t k = 0; k < steps; ++k) {
    plant.set_elevator_command(-ac.stick_gain * sim::input_stick(input, ac.stick_gain, static_cast<double>(k) / rate_hz));
    plant.advance_prepared(step);
    want.push_back(plant.theta());
    peak = std::max(peak, std::abs(plant.theta()));
  }
  EXPECT_GT(peak, 1.0 * std::numbers::pi / 180);  // the doublet moved it (the forward stick alone would pitch down)
  int off = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    EXPECT_NEAR(pitch[k], want[k], 1e-6 * peak) << "ATTITUDE " << k;
    off += std::abs(pitch[k] - want[k]) > 1e-6 * peak;
    if (off > 5) break;
  }
}
