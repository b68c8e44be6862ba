#include "plot/gnuplot.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <vector>

extern char** environ;

namespace reckon::plot {

namespace {

// Closes a file descriptor once (-1 afterwards).
void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

GnuplotRun run_gnuplot(const std::string& script, const std::filesystem::path& working_dir, const std::string& program) {
  GnuplotRun run;
  int in[2] = {-1, -1}, out[2] = {-1, -1};
  if (::pipe2(in, O_CLOEXEC) != 0) return run;
  if (::pipe2(out, O_CLOEXEC) != 0) {
    close_fd(in[0]);
    close_fd(in[1]);
    return run;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDERR_FILENO);
  if (!working_dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  std::string arg0 = program;
  std::array<char*, 2> argv = {arg0.data(), nullptr};
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close_fd(in[0]);
  close_fd(out[1]);
  if (spawned != 0) {
    close_fd(in[1]);
    close_fd(out[0]);
    run.output = "cannot start " + program;
    return run;
  }
  run.started = true;
  // Feed the script and collect the output together, so that neither side
  // blocks on a full pipe. A program that exits early closes its stdin:
  // writing then fails with EPIPE, which is not a signal for us.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  std::size_t written = 0;
  if (script.empty()) close_fd(in[1]);
  std::array<char, 4096> buf{};
  while (out[0] >= 0) {
    std::vector<pollfd> fds;
    fds.push_back({out[0], POLLIN, 0});
    if (in[1] >= 0) fds.push_back({in[1], POLLOUT, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (fds.size() > 1 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(in[1], script.data() + written, script.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      if (n < 0 && errno != EINTR && errno != EAGAIN) close_fd(in[1]);
      if (written == script.size()) close_fd(in[1]);
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t n = ::read(out[0], buf.data(), buf.size());
      if (n > 0) run.output.append(buf.data(), static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR) close_fd(out[0]);
    }
  }
  close_fd(in[1]);
  close_fd(out[0]);
  ::sigaction(SIGPIPE, &previous, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace reckon::plot
