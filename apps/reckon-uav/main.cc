// reckon-uav: a simulated aircraft that speaks MAVLink v2 over UDP. It steps
// an airframe from the catalogue in real time, sends ATTITUDE and the angle
// of attack (NAMED_VALUE_FLOAT "AOA") at --rate, HEARTBEAT at 1 Hz, flies
// the pitch stick of the MANUAL_CONTROL messages it receives, and answers
// TIMESYNC requests as they arrive (tc1 from the clock time_boot_ms comes
// from, sent to --to like the telemetry so the round trip covers its path).
// With --input it flies an identification input instead (sim's doublet or
// 3-2-1-1 as the stick that commands its elevator, timed from its first
// step), the received stick ignored: the flight-test engineer's programmed
// test input, pilot out of the loop.
#include <CLI/CLI.hpp>

#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>

#include "airframe/catalogue.h"
#include "common/error.h"
#include "common/error_line.h"
#include "common/number.h"
#include "common/option_checks.h"
#include "link/clock.h"
#include "link/clock_sync.h"
#include "link/frame.h"
#include "link/link_monitor.h"
#include "link/typed_messages.h"
#include "link/udp.h"
#include "lti/blas_threads.h"
#include "sim/identification_input.h"
#include "uav_plant.h"

namespace {

using namespace reckon;
using namespace reckon::link;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

double number(const std::string& field, const std::string& text) {
  const auto v = to_finite_number(text);
  if (!v) throw InputError(field, "'" + text + "'", "not a number");
  return *v;
}

double non_negative(const std::string& field, const std::string& text) {
  const double v = number(field, text);
  if (v < 0) throw InputError(field, text, "must be >= 0");
  return v;
}

struct Args {
  std::string aircraft = "utility-uav", port = "14560", to = "127.0.0.1:14550", seed = "1", rate = "130",
              turbulence = "none", noise_deg = "0.02", rate_noise_deg_s = "0.1", duration = "0", sysid = "1",
              stick_timeout = "0.5", input;
  bool json_out = false;
};

int run(const Args& a) {
  const airframe::Aircraft aircraft = airframe::load_catalogue_aircraft(a.aircraft);
  const double rate = number("--rate", a.rate);
  const double seed = number("--seed", a.seed);
  if (seed < 0 || seed != std::floor(seed) || seed > 9e15) throw InputError("--seed", a.seed, "must be a whole number >= 0");
  const double sysid = number("--sysid", a.sysid);
  if (sysid < 1 || sysid > 255 || sysid != std::floor(sysid)) throw InputError("--sysid", a.sysid, "must be an integer in [1, 255]");
  const double duration = non_negative("--duration", a.duration);
  const double stick_timeout = number("--stick-timeout", a.stick_timeout);
  constexpr double deg = M_PI / 180.0;
  uav::SensorNoise noise;
  noise.pitch_rad = noise.alpha_rad = non_negative("--noise-deg", a.noise_deg) * deg;
  noise.pitch_rate_rad_s = non_negative("--rate-noise-deg-s", a.rate_noise_deg_s) * deg;
  uav::UavPlant plant(aircraft, rate, uav::turbulence_level("--turbulence", a.turbulence), noise,
                      static_cast<std::uint64_t>(seed));
  LinkMonitor<ManualControl> stick_link(stick_timeout);
  std::optional<sim::InputDesign> input;
  if (!a.input.empty()) input = sim::parse_identification_input(a.input, "--input");

  UdpSocket sock("--port", "127.0.0.1", parse_port("--port", number("--port", a.port)));
  const Endpoint gcs = parse_endpoint("--to", a.to);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  FrameParser parser;
  Message in("HEARTBEAT");
  std::uint8_t seq = 0;
  const auto own_sysid = static_cast<std::uint8_t>(sysid);
  constexpr std::uint8_t own_compid = 1;  // MAV_COMP_ID_AUTOPILOT1
  auto send = [&](Message m) {
    m.seq = seq++;
    m.sysid = own_sysid;
    m.compid = own_compid;
    sock.send_to(gcs, encode_frame(m));
  };
  Heartbeat hb;
  hb.type = 1;       // MAV_TYPE_FIXED_WING
  hb.autopilot = 0;  // MAV_AUTOPILOT_GENERIC
  hb.system_status = 4;

  const double dt = plant.dt_s(), start = monotonic_s();
  std::uint64_t steps = 0, sent = 0, stick_msgs = 0, link_losses = 0, timesync_answered = 0;
  LinkState last_state = LinkState::waiting;
  std::vector<std::uint8_t> rx(kMaxDatagramBytes);
  // Everything waiting on the socket: the stick is flown from the next step,
  // a TIMESYNC request is answered at once, tc1 = now on the clock
  // time_boot_ms is stamped from (monotonic_ns, link/clock.h).
  // At most a budget of datagrams per call: under a flood the step loop (and
  // with it the telemetry rate) goes on; the excess is counted by the kernel.
  std::uint64_t ignored_messages = 0;
  auto receive_all = [&] {
    for (int budget = UdpSocket::kReceiveBudget; budget > 0; --budget) {
      auto d = sock.receive(rx);
      if (!d) break;
      parser.feed_datagram(d->bytes);
      while (parser.next(in))
        if (in.def->id == 69) {
          stick_link.on_sample(to_manual_control(in), d->rx_time_s);
          ++stick_msgs;
        } else if (in.def->id == 111) {
          if (auto answer = answer_timesync(in, monotonic_ns(), own_sysid, own_compid)) {
            send(to_message(*answer));
            ++sent;
            ++timesync_answered;
          }
        } else {
          ++ignored_messages;
        }
    }
  };
  double next_heartbeat = start;
  while (!g_stop) {
    const double now = monotonic_s();
    if (duration > 0 && now - start >= duration) break;
    receive_all();
    // Forward stick (x > 0) is nose down; x = INT16_MAX marks the axis
    // invalid. A silent ground station leaves the stick centred.
    const LinkState state = stick_link.update(now);
    if (state != last_state && state == LinkState::lost) {
      ++link_losses;
      std::cerr << "reckon-uav: " << to_string(state) << ": no MANUAL_CONTROL for " << stick_timeout
                << " s, stick centred\n";
    }
    last_state = state;
    double stick_aft = 0.0;
    if (state == LinkState::alive && stick_link.last_good()->x != std::numeric_limits<std::int16_t>::max())
      stick_aft = -stick_link.last_good()->x / 1000.0;
    // The input at this step's time on the step clock (step k holds over
    // [k dt, (k+1) dt)), not the wall clock: the flight is the same however
    // late a step runs.
    if (input) stick_aft = sim::input_stick(*input, aircraft.stick_gain, static_cast<double>(steps) * dt);
    plant.set_stick(stick_aft);
    plant.step();
    ++steps;

    const uav::Telemetry t = plant.telemetry();
    const std::uint32_t ms = ms32_of_ns(monotonic_ns());
    Attitude att;
    att.time_boot_ms = ms;
    att.pitch = static_cast<float>(t.theta_rad);
    att.pitchspeed = static_cast<float>(t.q_rad_s);
    send(to_message(att));
    send(to_message(NamedValueFloat{ms, kAngleOfAttackName, static_cast<float>(t.alpha_rad)}));
    sent += 2;
    if (now >= next_heartbeat) {
      send(to_message(hb));
      ++sent;
      next_heartbeat += 1.0;
    }
    // Wait for the next step on the socket rather than asleep, so a request
    // does not sit up to a step (7.7 ms at 130 Hz) before it is answered:
    // that wait would count as uplink delay and bias the station's offset by
    // half of it.
    const double next_step = start + static_cast<double>(steps) * dt;
    while (sock.wait_readable_until(next_step)) receive_all();
    sleep_until_s(next_step);  // the rest, if a signal cut the wait short
  }
  if (a.json_out) {
    const nlohmann::json doc = {{"aircraft", aircraft.name},      {"rate_hz", rate},
                                {"steps", steps},                 {"sent", sent},
                                {"manual_control_received", stick_msgs}, {"link_losses", link_losses},
                                {"timesync_answered", timesync_answered},
                                {"input", input ? nlohmann::json(a.input) : nlohmann::json(nullptr)},
                                {"duration_s", monotonic_s() - start},
                                {"dropped_bad_crc", parser.dropped().bad_crc},
                                {"dropped", {{"bad_crc", parser.dropped().bad_crc},
                                             {"truncated", parser.dropped().truncated},
                                             {"unknown_id", parser.dropped().unknown_id},
                                             {"signed", parser.dropped().signed_frames},
                                             {"bad_flags", parser.dropped().bad_flags},
                                             {"garbage_bytes", parser.dropped().garbage_bytes},
                                             {"ignored_messages", ignored_messages},
                                             {"kernel_overflow", sock.kernel_drops()}}}};
    std::cout << doc.dump(1) << std::endl;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  reckon::lti::use_single_threaded_blas();
  CLI::App app{"reckon-uav: a simulated aircraft speaking MAVLink v2 over UDP"};
  Args a;
  app.add_option("--aircraft", a.aircraft, "catalogue aircraft (default utility-uav; `reckon model list`)");
  app.add_option("--port", a.port, "UDP port to receive MANUAL_CONTROL on (default 14560)");
  app.add_option("--to", a.to, "HOST:PORT telemetry is sent to (default 127.0.0.1:14550)");
  app.add_option("--seed", a.seed, "random seed for turbulence and sensor noise (default 1)");
  app.add_option("--rate", a.rate, "simulation and telemetry rate, Hz (default 130)");
  app.add_option("--turbulence", a.turbulence, "none (default), light, moderate, severe");
  app.add_option("--noise-deg", a.noise_deg, "pitch and angle-of-attack sensor noise, standard deviation, deg (0.02)");
  app.add_option("--rate-noise-deg-s", a.rate_noise_deg_s, "pitch-rate sensor noise, deg/s (0.1)");
  app.add_option("--stick-timeout", a.stick_timeout, "centre the stick after S s without MANUAL_CONTROL (0.5)");
  app.add_option("--sysid", a.sysid, "MAVLink system id (default 1)");
  app.add_option("--duration", a.duration, "stop after S seconds (default 0: until interrupted)");
  app.add_option("--input", a.input,
                 "fly an identification input instead of the received stick: doublet|3211:amplitude_deg=A"
                 "[,pulse_s=W (0.5)][,start_s=S (1), from the first step]; A in deg of elevator");
  app.add_flag("--json", a.json_out, "print a JSON summary at exit");
  namespace L = reckon::limits;
  check_every_option(app, {{"--rate", L::rate_hz},
                           {"--duration", L::duration_or_forever_s},
                           {"--noise-deg", {0, 90, false, "deg", "a sensor noise"}},
                           {"--rate-noise-deg-s", {0, 1000, false, "deg/s", "a sensor noise"}},
                           {"--stick-timeout", {0, 3600, true, "s", "a stick timeout"}}});
  try {
    app.parse(argc, argv);
    return run(a);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return reckon::report_usage_error("reckon-uav", e.what());
  } catch (...) {
    return reckon::report_error("reckon-uav", std::current_exception());
  }
}
