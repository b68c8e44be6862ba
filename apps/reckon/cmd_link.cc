// reckon link listen | send | relay | messages: MAVLink v2 over UDP.
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
#include "link/clock.h"
#include "link/frame.h"
#include "link/latency.h"
#include "link/link_monitor.h"
#include "link/relay.h"
#include "link/udp.h"
#include "studies/link_json.h"

namespace reckon::cli {
namespace {

using nlohmann::json;
using namespace reckon::link;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }
void stop_on_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

// A whole number in [lo, hi], else InputError naming the field.
long parse_integer(const std::string& field, const std::string& text, double lo, double hi) {
  const double v = parse_number(field, text);
  if (v != std::floor(v) || v < lo || v > hi)
    throw InputError(field, text, "must be an integer in [" + format_number(lo) + ", " + format_number(hi) + "]");
  return static_cast<long>(v);
}

double parse_positive(const std::string& field, const std::string& text) {
  const double v = parse_number(field, text);
  if (!(v > 0)) throw InputError(field, text, "must be positive");
  return v;
}

double parse_probability(const std::string& field, const std::string& text) {
  const double v = parse_number(field, text);
  if (!(v >= 0 && v <= 1)) throw InputError(field, text, "must be a probability in [0, 1]");
  return v;
}

std::string fmt_hex(std::uint8_t b) {
  static const char* digits = "0123456789abcdef";
  return {digits[b >> 4], digits[b & 15]};
}

// ---- listen ---------------------------------------------------------------

// Messages `listen --json` keeps in its document (a flood must not exhaust memory).
constexpr std::size_t kMaxKeptMessages = 100000;

struct ListenArgs {
  std::string host = "127.0.0.1", port, count = "0", timeout = "10", link_timeout = "0.3";
  bool json_out = false, same_clock = false;
};

json latency_json(const LatencyEstimator& e) {
  return {{"samples", e.count()},       {"mean_s", e.mean_s()}, {"smoothed_s", e.smoothed_s()},
          {"jitter_s", e.jitter_s()},   {"min_s", e.min_s()},   {"max_s", e.max_s()}};
}

void run_listen(const ListenArgs& a) {
  const auto port = parse_port("--port", parse_number("--port", a.port));
  const long count = parse_integer("--count", a.count, 0, 1e9);
  const double timeout = parse_positive("--timeout", a.timeout);
  const double link_timeout = parse_positive("--link-timeout", a.link_timeout);
  UdpSocket sock("--port", a.host, port);
  stop_on_signals();
  LinkMonitor<bool> monitor(link_timeout);
  LatencyEstimator latency;
  FrameParser parser;
  Message m(*find_message(0u));
  json messages = json::array();
  const double start = monotonic_s();
  std::vector<std::uint8_t> rx(kMaxDatagramBytes);
  long received = 0;
  while (!g_stop && (count == 0 || received < count)) {
    const double left = start + timeout - monotonic_s();
    if (left <= 0) break;
    sock.wait_readable(std::min(left, 0.01));
    monitor.update(monotonic_s());
    // A budget per wake-up: under a flood the timeout and the count still end the listen.
    for (int budget = UdpSocket::kReceiveBudget; budget > 0; --budget) {
      auto d = sock.receive(rx);
      if (!d) break;
      parser.feed_datagram(d->bytes);
      while (parser.next(m) && (count == 0 || received < count)) {
        monitor.on_sample(true, d->rx_time_s);
        const FieldDef* stamp = m.def->field("time_boot_ms");
        if (a.same_clock && stamp) {
          const auto rx_ms = static_cast<std::uint32_t>(static_cast<std::uint64_t>(d->rx_time_s * 1e3));
          latency.add_transit(ms32_difference_s(rx_ms, static_cast<std::uint32_t>(m.read(*stamp))));
        }
        json j = {{"msgid", m.def->id},   {"name", m.def->name},   {"sysid", m.sysid},
                  {"compid", m.compid},   {"seq", m.seq},          {"fields", studies::message_fields_json(m)},
                  {"rx_time_s", d->rx_time_s - start}, {"from", d->from.str()}};
        if (!a.json_out) std::cout << j.dump() << "\n";
        // The JSON document keeps a bounded number of messages; the rest are counted.
        if (messages.size() < kMaxKeptMessages) messages.push_back(std::move(j));
        ++received;
      }
      if (count != 0 && received >= count) break;
    }
  }
  const json drops = studies::drops_json(parser.dropped());
  if (a.json_out) {
    json doc = {{"port", port},         {"duration_s", monotonic_s() - start},
                {"received", received}, {"messages_not_kept", received - static_cast<long>(messages.size())},
                {"messages", messages}, {"dropped", drops},
                {"kernel_drops", sock.kernel_drops()}};
    monitor.update(monotonic_s());
    doc["link"] = {{"state", to_string(monitor.state())}, {"losses", monitor.losses()},
                   {"timeout_s", link_timeout}};
    if (a.same_clock) doc["latency"] = latency_json(latency);
    print_json(doc);
  } else {
    std::cout << received << " messages; dropped " << drops.dump() << "; kernel drops " << sock.kernel_drops() << "\n";
  }
}

// ---- send -----------------------------------------------------------------

struct SendArgs {
  std::string to, message, set, count = "1", rate = "10", sysid = "255", compid = "190", seq = "0";
  bool stamp = false, json_out = false;
};

void run_send(const SendArgs& a) {
  const Endpoint to = parse_endpoint("--to", a.to);
  if (!find_message(a.message))
    throw InputError("--message", a.message, "unknown message (reckon link messages lists them)");
  Message m(a.message);
  if (!a.set.empty()) apply_assignments(m, a.set);
  const long count = parse_integer("--count", a.count, 1, 1e9);
  const double rate = parse_positive("--rate", a.rate);
  if (rate > 100000) throw InputError("--rate", a.rate, "must be at most 100000 Hz");
  m.sysid = static_cast<std::uint8_t>(parse_integer("--sysid", a.sysid, 1, 255));
  m.compid = static_cast<std::uint8_t>(parse_integer("--compid", a.compid, 0, 255));
  m.seq = static_cast<std::uint8_t>(parse_integer("--seq", a.seq, 0, 255));
  const FieldDef* stamp = m.def->field("time_boot_ms");
  if (a.stamp && !stamp) throw InputError("--stamp", a.message, "message has no time_boot_ms field");
  UdpSocket sock;
  stop_on_signals();
  const double start = monotonic_s();
  long sent = 0, failed = 0;
  std::string first_hex, first_failure;
  for (long i = 0; i < count && !g_stop; ++i) {
    if (a.stamp) m.write(*stamp, monotonic_ms32());
    const auto frame = encode_frame(m);
    if (i == 0)
      for (auto b : frame) first_hex += fmt_hex(b);
    if (sock.send_to(to, frame)) {
      ++sent;
    } else {
      if (!failed) first_failure = std::strerror(errno);
      ++failed;
    }
    m.seq = static_cast<std::uint8_t>(m.seq + 1);
    // Interrupted by SIGINT/SIGTERM, the wait ends at once and so does the loop.
    if (i + 1 < count) sleep_until_s_or_signal(start + static_cast<double>(i + 1) / rate);
  }
  if (failed)
    throw InputError("--to", to.str(), std::to_string(failed) + " of " + std::to_string(sent + failed) +
                                           " datagrams could not be sent: " + first_failure);
  if (a.json_out) {
    print_json({{"to", to.str()}, {"message", m.def->name}, {"sent", sent}, {"failed", failed},
                {"fields", studies::message_fields_json(m)}, {"first_frame_hex", first_hex}});
  } else {
    std::cout << "sent " << sent << " " << m.def->name << " to " << to.str() << "\n";
  }
}

// ---- relay ----------------------------------------------------------------

struct RelayArgs {
  std::string listen, forward, delay = "0", jitter = "0", loss = "0", duplicate = "0", quantum = "0", seed = "1",
                               direction = "both", duration = "0", host = "127.0.0.1";
  bool reorder = false, json_out = false;
};

void run_relay_command(const RelayArgs& a) {
  RelayConfig cfg;
  cfg.listen_host = a.host;
  cfg.listen_port = parse_port("--listen", parse_number("--listen", a.listen));
  cfg.forward = parse_endpoint("--forward", a.forward);
  EmulationConfig e;
  e.delay = DelayProfile::parse("--delay", a.delay);
  e.jitter_s = parse_number("--jitter", a.jitter);
  if (e.jitter_s < 0) throw InputError("--jitter", a.jitter, "must be >= 0 s");
  e.loss = parse_probability("--loss", a.loss);
  e.duplicate = parse_probability("--duplicate", a.duplicate);
  e.quantum_s = parse_number("--quantum", a.quantum);
  if (e.quantum_s < 0) throw InputError("--quantum", a.quantum, "must be >= 0 s");
  e.reorder = a.reorder;
  e.seed = static_cast<std::uint64_t>(parse_integer("--seed", a.seed, 0, 9e15));
  const double duration = parse_number("--duration", a.duration);
  if (duration < 0) throw InputError("--duration", a.duration, "must be >= 0 s (0: until interrupted)");
  cfg.duration_s = duration;
  if (a.direction != "both" && a.direction != "up" && a.direction != "down")
    throw InputError("--direction", a.direction, "must be both, up or down");
  // The unemulated direction passes straight through.
  cfg.up = a.direction == "down" ? EmulationConfig{} : e;
  cfg.down = a.direction == "up" ? EmulationConfig{} : e;
  cfg.down.seed = e.seed + 1;  // independent randomness per direction
  stop_on_signals();
  const RelayStats s = run_relay(cfg, &g_stop);
  const json doc = {{"listen_port", cfg.listen_port},     {"forward", cfg.forward.str()},
                    {"delay", e.delay.describe()},        {"jitter_s", e.jitter_s},
                    {"loss", e.loss},                     {"duplicate", e.duplicate},
                    {"quantum_s", e.quantum_s},           {"reorder", e.reorder},
                    {"direction", a.direction},           {"up", studies::emulation_json(s.up)},
                    {"down", studies::emulation_json(s.down)},     {"send_failures", s.send_failures},
                    {"kernel_drops", s.kernel_drops}};
  if (a.json_out) print_json(doc);
  else std::cout << doc.dump() << "\n";
}

// ---- messages -------------------------------------------------------------

void run_messages(bool json_out) {
  json list = json::array();
  for (const auto& d : all_messages()) {
    json fields = json::array();
    for (const auto& f : d.fields)
      fields.push_back({{"name", f.name}, {"type", type_name(f.type)}, {"count", f.count},
                        {"offset", f.offset}, {"extension", f.extension}});
    list.push_back({{"msgid", d.id}, {"name", d.name}, {"length", d.length}, {"base_length", d.base_length},
                    {"crc_extra", d.crc_extra}, {"fields", fields}});
  }
  if (json_out) {
    print_json({{"messages", list}});
  } else {
    for (const auto& d : all_messages())
      std::cout << d.id << "\t" << d.name << "\tlength " << int(d.length) << "\tcrc_extra " << int(d.crc_extra) << "\n";
  }
}

}  // namespace

void register_link_commands(CLI::App& app) {
  auto* link = app.add_subcommand("link", "MAVLink v2 over UDP: listen, send, relay with link emulation");
  link->require_subcommand(1);

  auto la = std::make_shared<ListenArgs>();
  auto* listen = link->add_subcommand("listen", "Decode MAVLink v2 datagrams arriving on a UDP port");
  listen->add_option("--port", la->port, "UDP port to bind")->required();
  listen->add_option("--host", la->host, "address to bind (default 127.0.0.1)");
  listen->add_option("--count", la->count, "stop after N messages (0: no limit)");
  listen->add_option("--timeout", la->timeout, "stop after S seconds (default 10)");
  listen->add_option("--link-timeout", la->link_timeout, "silence after which the link counts as lost, s (0.3)");
  listen->add_flag("--same-clock", la->same_clock,
                   "senders stamp time_boot_ms from this host's monotonic clock (reckon-uav, send --stamp): "
                   "report one-way latency and jitter");
  listen->add_flag("--json", la->json_out, "print one JSON document");
  listen->callback([la] { run_listen(*la); });

  auto sa = std::make_shared<SendArgs>();
  auto* send = link->add_subcommand("send", "Encode a MAVLink v2 message and send it over UDP");
  send->add_option("--to", sa->to, "HOST:PORT")->required();
  send->add_option("--message", sa->message, "HEARTBEAT, ATTITUDE, MANUAL_CONTROL, NAMED_VALUE_FLOAT")->required();
  send->add_option("--set", sa->set, "FIELD=VALUE[,FIELD=VALUE...] (MAVLink units: rad, rad/s, ms)");
  send->add_option("--count", sa->count, "number of messages (default 1)");
  send->add_option("--rate", sa->rate, "messages per second (default 10)");
  send->add_option("--sysid", sa->sysid, "sender system id (default 255, a ground station)");
  send->add_option("--compid", sa->compid, "sender component id (default 190)");
  send->add_option("--seq", sa->seq, "first sequence number (default 0)");
  send->add_flag("--stamp", sa->stamp, "set time_boot_ms to the monotonic clock at each send");
  send->add_flag("--json", sa->json_out, "print one JSON document");
  send->callback([sa] { run_send(*sa); });

  auto ra = std::make_shared<RelayArgs>();
  auto* relay = link->add_subcommand("relay", "Relay UDP datagrams through an emulated link");
  relay->add_option("--listen", ra->listen, "UDP port clients send to")->required();
  relay->add_option("--forward", ra->forward, "HOST:PORT datagrams are forwarded to")->required();
  relay->add_option("--delay", ra->delay, "added delay: S, ramp:D0:D1:DURATION, steps:T=D,..., square:LOW:HIGH:PERIOD");
  relay->add_option("--jitter", ra->jitter, "standard deviation of added Gaussian delay, s");
  relay->add_option("--loss", ra->loss, "probability a datagram is dropped");
  relay->add_option("--duplicate", ra->duplicate, "probability a datagram is delivered twice");
  relay->add_option("--quantum", ra->quantum, "deliver only on multiples of this frame time, s");
  relay->add_flag("--reorder", ra->reorder, "let jitter reorder datagrams (default: FIFO)");
  relay->add_option("--seed", ra->seed, "random seed (default 1)");
  relay->add_option("--direction", ra->direction, "both (default), up (to --forward) or down (replies)");
  relay->add_option("--duration", ra->duration, "stop after S seconds (default 0: until interrupted)");
  relay->add_option("--host", ra->host, "address to bind (default 127.0.0.1)");
  relay->add_flag("--json", ra->json_out, "print the statistics as one JSON document at exit");
  relay->callback([ra] { run_relay_command(*ra); });

  auto mj = std::make_shared<bool>(false);
  auto* msgs = link->add_subcommand("messages", "The MAVLink messages reckon decodes, with wire layout");
  msgs->add_flag("--json", *mj, "print one JSON document");
  msgs->callback([mj] { run_messages(*mj); });
}

}  // namespace reckon::cli
