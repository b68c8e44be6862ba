#include "common/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace reckon {

ProgressBar::ProgressBar(std::string what, bool quiet)
    : what_(std::move(what)), on_(!quiet && isatty(STDERR_FILENO) != 0) {}

std::string ProgressBar::eta_text(double elapsed_s, long long done, long long total) {
  if (done <= 0 || total <= 0 || done > total) return "";
  const double left_s = elapsed_s * static_cast<double>(total - done) / static_cast<double>(done);
  const long long s = std::llround(left_s);
  char b[48];
  if (s >= 60) std::snprintf(b, sizeof b, "ETA %lld min %lld s", s / 60, s % 60);
  else std::snprintf(b, sizeof b, "ETA %lld s", s);
  return b;
}

void ProgressBar::update(long long done, long long total) {
  if (!on_ || total <= 0) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {  // the clock starts with the work, not with the bar
    started_ = true;
    start_ = now;
  }
  const bool last = done >= total;
  if (!last && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int width = 30;
  const int filled = static_cast<int>(static_cast<double>(width) * static_cast<double>(done) / static_cast<double>(total));
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(static_cast<std::size_t>(width), ' ');
  std::fprintf(stderr, "\r[%s] %lld/%lld %s  %-18s", bar.c_str(), done, total, what_.c_str(),
               last ? "" : eta_text(elapsed, done, total).c_str());
  if (last) {
    std::fprintf(stderr, "\n");
    finished_ = true;
  }
  std::fflush(stderr);
}

}  // namespace reckon
