#include "link/udp.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <algorithm>
#include <cstring>
#include <ctime>

#include "common/error.h"
#include "link/clock.h"

namespace reckon::link {
namespace {

int open_socket() {
  int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw NumericalError(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  const int on = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);  // best effort: the count stays 0 where unsupported
  return fd;
}

sockaddr_in resolve(const std::string& field, const std::string& host, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (host.empty() || host == "localhost") {
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
  }
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) == 1) return a;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  int rc = getaddrinfo(host.c_str(), nullptr, &hints, &res);
  if (rc != 0 || !res) throw InputError(field, host, std::string("unknown host: ") + gai_strerror(rc));
  a.sin_addr = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
  freeaddrinfo(res);
  return a;
}

int poll_ms(double timeout_s) {
  if (!(timeout_s > 0)) return 0;
  return static_cast<int>(std::min(std::ceil(timeout_s * 1000.0), 1e9));
}

}  // namespace

std::string Endpoint::str() const {
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &addr.sin_addr, buf, sizeof buf);
  return std::string(buf) + ":" + std::to_string(port());
}

std::uint16_t Endpoint::port() const { return ntohs(addr.sin_port); }

bool Endpoint::operator==(const Endpoint& o) const {
  return addr.sin_addr.s_addr == o.addr.sin_addr.s_addr && addr.sin_port == o.addr.sin_port;
}

std::uint16_t parse_port(const std::string& field, double value, bool allow_zero) {
  if (!(value == std::floor(value)) || value < (allow_zero ? 0 : 1) || value > 65535)
    throw InputError(field, format_number(value), allow_zero ? "must be an integer port in [0, 65535]"
                                                             : "must be an integer port in [1, 65535]");
  return static_cast<std::uint16_t>(value);
}

Endpoint parse_endpoint(const std::string& field, const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) throw InputError(field, "'" + text + "'", "expected HOST:PORT");
  const std::string port_text = text.substr(colon + 1);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 1 || port > 65535)
    throw InputError(field, "'" + text + "'", "port must be an integer in [1, 65535]");
  return Endpoint{resolve(field, text.substr(0, colon), static_cast<std::uint16_t>(port))};
}

UdpSocket::UdpSocket() : fd_(open_socket()) {}

UdpSocket::UdpSocket(const std::string& field, const std::string& host, std::uint16_t port) : fd_(open_socket()) {
  sockaddr_in a = resolve(field, host, port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(field, host + ":" + std::to_string(port), std::string("cannot bind: ") + std::strerror(err));
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_), kernel_drops_(o.kernel_drops_) { o.fd_ = -1; }

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    kernel_drops_ = o.kernel_drops_;
    o.fd_ = -1;
  }
  return *this;
}

bool UdpSocket::send_to(const Endpoint& to, std::span<const std::uint8_t> bytes) {
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to.addr),
                             sizeof to.addr);
  return n == static_cast<ssize_t>(bytes.size());
}

std::optional<Datagram> UdpSocket::receive(std::span<std::uint8_t> buffer) {
  sockaddr_in from{};
  socklen_t from_len = sizeof from;
  // MSG_TRUNC: the datagram's real length is returned even when it is longer than the buffer.
  iovec iov{buffer.data(), buffer.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_name = &from;
  msg.msg_namelen = from_len;
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_TRUNC);
  if (n < 0) return std::nullopt;  // EAGAIN, or an ICMP error from an earlier send
  // The kernel's cumulative overflow count rides on each datagram (a u32).
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t drops = 0;
      std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
      kernel_drops_ = drops;
    }
  Datagram d;
  d.rx_time_s = monotonic_s();
  const auto len = static_cast<std::size_t>(n);
  d.truncated = len > buffer.size();
  d.bytes = buffer.first(std::min(len, buffer.size()));
  d.from.addr = from;
  return d;
}

bool UdpSocket::wait_readable(double timeout_s) const {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, poll_ms(timeout_s)) > 0 && (p.revents & POLLIN);
}

bool UdpSocket::wait_readable_until(double deadline_s) const {
  const double left = deadline_s - monotonic_s();
  if (!(left > 0)) return false;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(std::floor(left));
  ts.tv_nsec = static_cast<long>((left - std::floor(left)) * 1e9);
  pollfd p{fd_, POLLIN, 0};
  return ::ppoll(&p, 1, &ts, nullptr) > 0 && (p.revents & POLLIN);
}

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

std::vector<std::size_t> wait_any(std::span<UdpSocket* const> sockets, double timeout_s) {
  std::vector<pollfd> p;
  for (auto* s : sockets) p.push_back({s->fd(), POLLIN, 0});
  std::vector<std::size_t> ready;
  if (::poll(p.data(), p.size(), poll_ms(timeout_s)) <= 0) return ready;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i].revents & POLLIN) ready.push_back(i);
  return ready;
}

}  // namespace reckon::link
