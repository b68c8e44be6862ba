#pragma once
// For the tests that start the real reckon-uav binary: a free loopback port,
// the child started with posix_spawn (no shell) and its stdout on a pipe,
// and that stdout read to its end. Test-only; shared by uav_timesync_test
// and uav_input_test.
#include <spawn.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "link/udp.h"

extern char** environ;

namespace reckon::uav_test {

// A port nobody holds right now (bound and released).
inline std::uint16_t free_port() {
  link::UdpSocket s("port", "127.0.0.1", 0);
  return s.local_port();
}

struct Child {
  pid_t pid = -1;
  int out_fd = -1;
};

inline Child spawn(const std::vector<std::string>& args) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Child c;
  if (posix_spawn(&c.pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  close(fds[1]);
  c.out_fd = fds[0];
  return c;
}

inline std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = read(fd, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  close(fd);
  return out;
}

}  // namespace reckon::uav_test
