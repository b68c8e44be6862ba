#include "link/relay.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "link/clock.h"

namespace reckon::link {

RelayStats run_relay(const RelayConfig& cfg, const std::atomic<bool>* stop) {
  UdpSocket listen("--listen", cfg.listen_host, cfg.listen_port);
  UdpSocket toward;  // ephemeral port facing the forward address
  const double start = monotonic_s();
  EmulationConfig up_cfg = cfg.up, down_cfg = cfg.down;
  up_cfg.max_in_flight = std::min(up_cfg.max_in_flight, kRelayMaxInFlight);
  down_cfg.max_in_flight = std::min(down_cfg.max_in_flight, kRelayMaxInFlight);
  LinkEmulator<std::vector<std::uint8_t>> up(up_cfg, start), down(down_cfg, start);
  std::optional<Endpoint> client;
  RelayStats stats;
  std::vector<std::uint8_t> item, rx(kMaxDatagramBytes);
  UdpSocket* sockets[] = {&listen, &toward};

  while (!(stop && stop->load())) {
    const double now = monotonic_s();
    if (cfg.duration_s > 0 && now - start >= cfg.duration_s) break;
    // Sleep until the next delivery, a new datagram, or 10 ms (to see *stop).
    double wait = 0.01;
    for (auto due : {up.next_due_s(), down.next_due_s()})
      if (due) wait = std::min(wait, *due - now);
    if (cfg.duration_s > 0) wait = std::min(wait, start + cfg.duration_s - now);
    if (wait > 0) wait_any(sockets, wait);

    // The emulators hold a copy of each datagram until it is due.
    // A budget per socket and iteration: a flood cannot starve the deliveries below.
    for (int k = 0; k < UdpSocket::kReceiveBudget; ++k) {
      auto d = listen.receive(rx);
      if (!d) break;
      client = d->from;
      up.push(std::vector<std::uint8_t>(d->bytes.begin(), d->bytes.end()), d->rx_time_s);
    }
    for (int k = 0; k < UdpSocket::kReceiveBudget; ++k) {
      auto d = toward.receive(rx);
      if (!d) break;
      if (d->from == cfg.forward) down.push(std::vector<std::uint8_t>(d->bytes.begin(), d->bytes.end()), d->rx_time_s);
    }

    const double t = monotonic_s();
    while (up.pop(t, item))
      if (!toward.send_to(cfg.forward, item)) ++stats.send_failures;
    while (down.pop(t, item))
      if (!client || !listen.send_to(*client, item)) ++stats.send_failures;
  }
  stats.up = up.stats();
  stats.down = down.stats();
  stats.kernel_drops = listen.kernel_drops() + toward.kernel_drops();
  return stats;
}

}  // namespace reckon::link
