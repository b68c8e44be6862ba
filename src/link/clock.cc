#include "link/clock.h"

#include <cerrno>
#include <cmath>
#include <ctime>

namespace reckon::link {

double monotonic_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + static_cast<std::int64_t>(ts.tv_nsec);
}

std::uint32_t monotonic_ms32() { return ms32_of_ns(monotonic_ns()); }

double ms32_difference_s(std::uint32_t a, std::uint32_t b) {
  return 1e-3 * static_cast<double>(static_cast<std::int32_t>(a - b));
}

void sleep_until_s(double t_s) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(std::floor(t_s));
  ts.tv_nsec = static_cast<long>((t_s - std::floor(t_s)) * 1e9);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

bool sleep_until_s_or_signal(double t_s) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(std::floor(t_s));
  ts.tv_nsec = static_cast<long>((t_s - std::floor(t_s)) * 1e9);
  return clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != EINTR;
}

}  // namespace reckon::link
