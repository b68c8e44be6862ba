#pragma once
// A progress bar on stderr for long work: "[#####     ] 120/560 runs  ETA 4 s".
// Silent when stderr is not a terminal (a script, a log, a pipe) or when the
// caller asks for quiet, so it never mixes into captured output. Safe to
// call from worker threads (calls are serialised).
#include <chrono>
#include <mutex>
#include <string>

namespace reckon {

class ProgressBar {
 public:
  // `what` names the unit counted ("runs", "points"). Shown only when
  // !quiet and stderr is a terminal.
  ProgressBar(std::string what, bool quiet);
  // Work done so far of total; draws at most ~10 times a second and always
  // at the end (then ends the line).
  void update(long long done, long long total);
  bool shown() const { return on_; }
  // "ETA 1 min 5 s" from the elapsed time and the fraction done; empty until
  // something is done. Public for the tests.
  static std::string eta_text(double elapsed_s, long long done, long long total);

 private:
  std::string what_;
  bool on_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool started_ = false, finished_ = false;
};

}  // namespace reckon
