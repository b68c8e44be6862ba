#pragma once
// A UDP relay that passes datagrams through link emulators: from clients on
// the listen port to the forward address ("up"), and replies from the forward
// address back to the most recent client ("down").
#include <atomic>
#include <cstdint>
#include <string>

#include "link/link_emulator.h"
#include "link/udp.h"

namespace reckon::link {

// Datagrams one direction of the relay holds at once (4096 x 64 KiB at most):
// 10 s (the delay bound) of 130 Hz telemetry, three messages a frame.
inline constexpr std::size_t kRelayMaxInFlight = 4096;

struct RelayConfig {
  std::string listen_host = "127.0.0.1";
  std::uint16_t listen_port = 0;
  Endpoint forward;
  EmulationConfig up;    // client -> forward
  EmulationConfig down;  // forward -> client
  double duration_s = 0.0;  // 0: until *stop becomes true
};

struct RelayStats {
  EmulationStats up, down;
  std::uint64_t send_failures = 0;
  std::uint64_t kernel_drops = 0;  // datagrams the kernel dropped on the relay's two sockets (SO_RXQ_OVFL)
};

// Runs until duration_s passes or *stop is set. Throws InputError if the
// listen port cannot be bound.
RelayStats run_relay(const RelayConfig& cfg, const std::atomic<bool>* stop = nullptr);

}  // namespace reckon::link
