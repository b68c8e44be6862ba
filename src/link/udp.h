#pragma once
// Non-blocking IPv4 UDP sockets. Every received datagram carries its arrival
// time on the monotonic clock.
#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace reckon::link {

struct Endpoint {
  sockaddr_in addr{};
  std::string str() const;  // "127.0.0.1:14550"
  std::uint16_t port() const;
  bool operator==(const Endpoint& o) const;
};

// "HOST:PORT" (HOST a dotted quad or a name; "localhost" by default when only
// ":PORT" is given). Throws InputError naming `field`.
Endpoint parse_endpoint(const std::string& field, const std::string& text);
// Checks a port number given on the command line; throws InputError.
std::uint16_t parse_port(const std::string& field, double value, bool allow_zero = false);

// The largest UDP payload: a buffer this long never truncates.
inline constexpr std::size_t kMaxDatagramBytes = 65536;

// One received datagram, its bytes inside the caller's buffer (valid until
// that buffer is reused).
struct Datagram {
  std::span<const std::uint8_t> bytes;
  Endpoint from;
  double rx_time_s = 0.0;  // monotonic
  bool truncated = false;  // longer than the buffer: the rest was discarded
};

class UdpSocket {
 public:
  // Binds to host:port (port 0 picks a free one). Throws InputError naming
  // `field` if the address cannot be bound.
  UdpSocket(const std::string& field, const std::string& host, std::uint16_t port);
  // An unbound (ephemeral port) socket for sending.
  UdpSocket();
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  UdpSocket(UdpSocket&& o) noexcept;
  // At most this many datagrams are read per call of a service loop (relay,
  // reckon-uav): a flood then delays the next read, never the loop's own work
  // (telemetry, deliveries); the excess waits in, or overflows, the kernel's
  // buffer and is counted there.
  static constexpr int kReceiveBudget = 256;
  UdpSocket& operator=(UdpSocket&& o) noexcept;

  // Never blocks; returns false if the kernel would not take the datagram.
  bool send_to(const Endpoint& to, std::span<const std::uint8_t> bytes);
  // Never blocks; nullopt when nothing is waiting. The datagram is read
  // into `buffer` (the caller's, reused from call to call: no allocation per
  // datagram); kMaxDatagramBytes holds any.
  std::optional<Datagram> receive(std::span<std::uint8_t> buffer);
  // Waits up to timeout_s for a datagram (poll); true if one is waiting.
  bool wait_readable(double timeout_s) const;
  // Waits until a datagram is waiting (true) or the monotonic clock reaches
  // deadline_s (false; also on a signal), timed to the nanosecond (ppoll),
  // not poll's millisecond: a paced loop can wait on its socket.
  bool wait_readable_until(double deadline_s) const;
  std::uint16_t local_port() const;
  int fd() const { return fd_; }
  // Datagrams the kernel dropped because this socket's receive buffer was
  // full (SO_RXQ_OVFL), as last reported with a received datagram: what a
  // flood cost, counted rather than lost silently.
  std::uint64_t kernel_drops() const { return kernel_drops_; }

 private:
  int fd_ = -1;
  std::uint64_t kernel_drops_ = 0;
};

// Waits until any of the sockets is readable or timeout_s passes; returns
// the indices of readable ones.
std::vector<std::size_t> wait_any(std::span<UdpSocket* const> sockets, double timeout_s);

}  // namespace reckon::link
