// A path that cannot be written and a disk that fills: a clear error, never a
// crash, and no committed sample lost.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <vector>

#include "common/error.h"
#include "record/session_reader.h"
#include "record/session_recorder.h"
#include "record/sqlite.h"
#include "temp_dir.h"

namespace reckon::record {
namespace {

using testing::TempDir;

// A small tmpfs of our own, when we may mount one (root in the CI machine);
// the real "disk full" and "read-only file system" of the kernel.
class Tmpfs {
 public:
  Tmpfs(const std::string& dir, const std::string& size) : dir_(dir) {
    ::mkdir(dir.c_str(), 0755);
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool remount_read_only() { return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0; }

 private:
  std::string dir_;
  bool mounted_ = false;
};

Sample frame(int i) {
  Sample s;
  s.t_s = i / 60.0;
  s.theta_T_deg = i;
  s.theta_D_deg = -i;
  s.stick = 1e-3 * i;
  return s;
}

void begin(SessionRecorder& rec) {
  Session s;
  s.station_version = "test";
  rec.begin_session(s);
  rec.add_pilot({1, 1500, PilotRole::pilot});
  TestPoint p;
  p.number = 1111;
  p.planned_order = 1;
  rec.add_test_point(p);
}

std::string integrity(const std::string& path) {
  sql::Connection db(path, SQLITE_OPEN_READWRITE);
  sql::Statement q(db, "PRAGMA integrity_check");
  return q.step() ? q.text(0) : "";
}

// The samples read back are exactly frames 0..n-1.
void expect_prefix(const std::vector<Sample>& got, std::size_t n) {
  ASSERT_EQ(got.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(got[i].t_s, frame(static_cast<int>(i)).t_s) << i;
    ASSERT_EQ(got[i].stick, frame(static_cast<int>(i)).stick) << i;
  }
}

TEST(RecordErrors, FolderThatDoesNotExist) {
  TempDir dir;
  const auto path = dir.file("no/such/folder/s.db");
  try {
    SessionRecorder rec(path);
    ADD_FAILURE() << "opened " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "db");
    EXPECT_EQ(e.value(), path);
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    std::printf("message: %s\n", e.what());
  }
  try {
    SessionRecorder rec(dir.path().string());  // a folder, not a file
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "db");
    EXPECT_NE(std::string(e.what()).find("folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SessionReader{path}, InputError);
}

TEST(RecordErrors, ReadOnlyFile) {
  TempDir dir;
  if (::geteuid() != 0) {
    // Not root: file permissions are enough.
    const auto path = dir.file("ro.db");
    { SessionRecorder rec(path); }
    ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
    EXPECT_THROW(SessionRecorder{path}, InputError);
    return;
  }
  // Root writes through permission bits: a read-only file system it is.
  Tmpfs fs(dir.file("mnt"), "2m");
  if (!fs.mounted()) GTEST_SKIP() << "root but cannot mount a tmpfs here: errno " << errno;
  const auto path = dir.file("mnt/ro.db");
  {
    SessionRecorder rec(path);
    begin(rec);
  }
  ASSERT_TRUE(fs.remount_read_only());
  try {
    SessionRecorder rec(path);
    ADD_FAILURE() << "opened a file on a read-only file system for writing";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "db");
    EXPECT_NE(std::string(e.what()).find("cannot be written"), std::string::npos) << e.what();
    std::printf("message: %s\n", e.what());
  }
}

TEST(RecordErrors, FullDatabaseKeepsWhatWasCommitted) {
  TempDir dir;
  const auto path = dir.file("s.db");
  RecorderOptions o;
  o.max_database_bytes = 160 * 1024;  // the schema takes ~70 kB; room for ~2000 frames
  o.commit_interval_s = 1.0;
  std::int64_t committed = 0;
  {
    SessionRecorder rec(path, o);
    begin(rec);
    const auto pass = rec.begin_pass(1111, 1);
    int i = 0;
    bool failed = false;
    for (; i < 20000 && !failed; ++i) {
      ASSERT_TRUE(rec.record_sample(pass, frame(i)));
      if (i % 100 == 99) {
        try {
          rec.flush();
        } catch (const RecordError& e) {
          failed = true;
          EXPECT_TRUE(e.disk_full()) << e.what();
          EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
        }
      }
    }
    ASSERT_TRUE(failed) << "the cap was never reached";
    const auto st = rec.status();
    EXPECT_FALSE(st.writing);
    EXPECT_NE(st.last_error.find("retried"), std::string::npos) << st.last_error;
    std::printf("status: %s\n", st.last_error.c_str());
    EXPECT_GE(st.committed_samples, 300);
    EXPECT_EQ(st.queued_samples, 100u);  // the failed batch is still held
    committed = st.committed_samples;
    // Ending the pass needs room too: refused the same way, pass left open.
    EXPECT_THROW(rec.end_pass(pass, {0.02, 1, 1, 10, 20}), RecordError);
    // Destroyed while full: the last try fails quietly; nothing committed is touched.
  }
  EXPECT_EQ(integrity(path), "ok");
  SessionReader r(path);
  expect_prefix(r.samples(1), static_cast<std::size_t>(committed));
  EXPECT_EQ(r.passes().at(0).status, PassStatus::open);
}

TEST(RecordErrors, FullDiskThenRoomAgainLosesNothing) {
  TempDir dir;
  Tmpfs fs(dir.file("mnt"), "512k");
  if (!fs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?): errno " << errno;
  const auto path = dir.file("mnt/s.db");
  RecorderOptions o;
  o.commit_interval_s = 1.0;
  SessionRecorder rec(path, o);
  begin(rec);
  const auto pass = rec.begin_pass(1111, 1);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(rec.record_sample(pass, frame(i)));
  rec.flush();
  // Fill the file system to the last byte.
  const auto filler = dir.file("mnt/filler");
  {
    std::ofstream f(filler, std::ios::binary);
    std::vector<char> block(4096, 'x');
    while (f.write(block.data(), static_cast<std::streamsize>(block.size()))) {}
  }
  int i = 200;
  bool failed = false;
  for (; i < 20000 && !failed; ++i) {
    ASSERT_TRUE(rec.record_sample(pass, frame(i)));
    if (i % 200 == 199) {
      try {
        rec.flush();
      } catch (const RecordError& e) {
        failed = true;
        EXPECT_TRUE(e.disk_full() || e.sqlite_code() == SQLITE_IOERR) << e.what();
        std::printf("message: %s\n", e.what());
      }
    }
  }
  ASSERT_TRUE(failed) << "the tmpfs never filled";
  EXPECT_FALSE(rec.status().writing);
  const auto written = i;  // frames 0..i-1 were handed over
  // Room again: the held rows go in at the next commit, none lost.
  std::filesystem::remove(filler);
  rec.flush();
  EXPECT_TRUE(rec.status().writing);
  EXPECT_EQ(rec.status().committed_samples, written);
  rec.end_pass(pass, {0.02, 1, 1, 10, 20});
  EXPECT_EQ(integrity(path), "ok");
  expect_prefix(SessionReader(path).samples(pass), static_cast<std::size_t>(written));
}

}  // namespace
}  // namespace reckon::record
