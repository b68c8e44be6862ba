// kill -9 at a random-ish moment: the database opens, passes integrity_check,
// holds a gapless prefix of what the child handed over, misses at most the
// last second of it, and a restarted recorder appends to the same session.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>

#include "record/session_reader.h"
#include "record/session_recorder.h"
#include "record/sqlite.h"
#include "temp_dir.h"

namespace reckon::record {
namespace {

using testing::TempDir;

// Must match crash_child.cc.
Sample crash_frame(std::int64_t i, double t_s) {
  Sample s;
  s.t_s = t_s;
  s.theta_T_deg = static_cast<double>(i % 997) * 0.01;
  s.theta_D_deg = std::sin(static_cast<double>(i));
  s.stick = static_cast<double>(i) * 1e-6;
  s.measured_latency_s = 0.15;
  return s;
}

struct Marker {
  std::int64_t i;
  double t_s;
};
static_assert(sizeof(Marker) == 16);

struct Killed {
  std::int64_t last_handed = -1;  // the child's last frame handed to the recorder
  double last_handed_t_s = 0;     // and its pass-clock time
  double ran_s = 0;
};

// Starts the child on `db`, kills it with SIGKILL after `after_s`, and
// returns the last frame number it reported.
Killed run_and_kill(const std::string& db, double after_s) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl(RECKON_CRASH_CHILD, RECKON_CRASH_CHILD, db.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  Killed k;
  Marker buf[256];
  std::size_t carry = 0;  // bytes of a partial marker (pipes deliver whole writes <= PIPE_BUF, but be safe)
  unsigned char partial[sizeof(Marker)];
  auto take = [&](const unsigned char* p, std::size_t n) {
    while (n > 0) {
      const std::size_t c = std::min(n, sizeof partial - carry);
      std::memcpy(partial + carry, p, c);
      carry += c;
      p += c;
      n -= c;
      if (carry == sizeof partial) {
        Marker m;
        std::memcpy(&m, partial, sizeof partial);
        k.last_handed = m.i;
        k.last_handed_t_s = m.t_s;
        carry = 0;
      }
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + std::chrono::duration<double>(after_s);
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, 5) > 0) {
      const auto n = ::read(fds[0], buf, sizeof buf);
      if (n <= 0) break;  // the child died by itself
      take(reinterpret_cast<unsigned char*>(buf), static_cast<std::size_t>(n));
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child exited by itself: status " << status;
  // What it wrote before dying is still in the pipe.
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
    take(reinterpret_cast<unsigned char*>(buf), static_cast<std::size_t>(n));
  ::close(fds[0]);
  k.ran_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return k;
}

std::string integrity(const std::string& path) {
  sql::Connection db(path, SQLITE_OPEN_READWRITE);
  sql::Statement q(db, "PRAGMA integrity_check");
  return q.step() ? q.text(0) : "";
}

TEST(RecordCrash, KillNineLosesAtMostTheLastSecondAndResumeAppends) {
  TempDir dir;
  const auto path = dir.file("crash.db");
  std::random_device rd;
  std::mt19937 rng(rd());
  // The first kill is early (during the schema, the session or the first
  // commit); the rest at random moments during a pass.
  std::vector<double> kill_after_s{std::uniform_real_distribution<double>(0.02, 0.2)(rng)};
  std::uniform_real_distribution<double> when(0.3, 1.6);
  for (int k = 0; k < 4; ++k) kill_after_s.push_back(when(rng));
  std::size_t passes_seen = 0;
  for (std::size_t run = 0; run < kill_after_s.size(); ++run) {
    SCOPED_TRACE("run " + std::to_string(run) + ", killed after " + std::to_string(kill_after_s[run]) + " s");
    const Killed k = run_and_kill(path, kill_after_s[run]);
    if (!std::filesystem::exists(path)) {
      ASSERT_LT(k.last_handed, 0);
      std::printf("run %zu: killed after %.3f s, before it created the file\n", run, k.ran_s);
      continue;
    }
    EXPECT_EQ(integrity(path), "ok");
    if (k.last_handed < 0) {
      // Killed before its first frame: whatever it got to (schema, session,
      // a pass) must be whole; count the passes it left for the next check.
      sql::Connection db(path, SQLITE_OPEN_READWRITE);
      if (db.query_int("SELECT count(*) FROM sqlite_schema WHERE name = 'pass'") == 1)
        passes_seen = static_cast<std::size_t>(db.query_int("SELECT count(*) FROM pass"));
      std::printf("run %zu: killed after %.3f s, before its first frame (%zu passes)\n", run, k.ran_s, passes_seen);
      continue;
    }
    SessionReader r(path);
    const auto passes = r.passes();
    ASSERT_EQ(passes.size(), passes_seen + 1);
    passes_seen = passes.size();
    EXPECT_EQ(r.sessions().size(), 1u);
    // Every earlier pass was left open by its kill and marked incomplete by
    // the next run's resume; this one is still open.
    for (std::size_t p = 0; p + 1 < passes.size(); ++p) EXPECT_EQ(passes[p].status, PassStatus::incomplete);
    EXPECT_EQ(passes.back().status, PassStatus::open);
    const auto samples = r.samples(passes.back().id);
    const auto handed = k.last_handed + 1;
    ASSERT_LE(static_cast<std::int64_t>(samples.size()), handed);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample want = crash_frame(static_cast<std::int64_t>(i), samples[i].t_s);
      ASSERT_EQ(samples[i].stick, want.stick) << "gap or reorder at " << i;
      if (i > 0) {
        ASSERT_GT(samples[i].t_s, samples[i - 1].t_s) << i;
      }
      ASSERT_EQ(samples[i].theta_T_deg, want.theta_T_deg) << i;
      ASSERT_EQ(samples[i].theta_D_deg, want.theta_D_deg) << i;
    }
    // The loss on the child's own pass clock: from its last committed frame
    // to the last frame it handed over.
    const double lost_s = k.last_handed_t_s - (samples.empty() ? 0.0 : samples.back().t_s);
    std::printf("run %zu: killed after %.3f s, %lld frames handed over, %zu committed, lost %.3f s\n", run, k.ran_s,
                static_cast<long long>(handed), samples.size(), lost_s);
    EXPECT_GE(lost_s, 0.0);
    EXPECT_LE(lost_s, 1.0) << "more than the last second lost";
    EXPECT_EQ(r.telemetry(passes.back().id).size() <= static_cast<std::size_t>(handed), true);
  }
  ASSERT_GE(passes_seen, 3u) << "too few runs reached a pass to say anything";
  // A restarted recorder appends to the same session.
  SessionRecorder rec(path);
  const auto report = rec.resume();
  EXPECT_EQ(report.session.station_version, "record_crash_child");
  ASSERT_EQ(report.marked_incomplete.size(), 1u);
  const auto pass = rec.begin_pass(1111, 1);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(rec.record_sample(pass, crash_frame(i, i / 30.0)));
  rec.end_pass(pass, {0.02, 1, 1, 10, 20});
  SessionReader r(path);
  const auto passes = r.passes();
  ASSERT_EQ(passes.size(), passes_seen + 1);
  EXPECT_EQ(passes.back().status, PassStatus::complete);
  EXPECT_EQ(r.samples(pass).size(), 10u);
  for (std::size_t p = 0; p + 1 < passes.size(); ++p) EXPECT_EQ(passes[p].status, PassStatus::incomplete);
  EXPECT_EQ(integrity(path), "ok");
}

}  // namespace
}  // namespace reckon::record
