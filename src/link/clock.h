#pragma once
// Time stamps. The monotonic clock on Linux counts from the machine's boot,
// so processes on one host share it: a sender's time_boot_ms and the
// receiver's arrival time are on the same time base (one-way latency on
// loopback or through a local relay is then directly measurable).
#include <cstdint>

namespace reckon::link {

// Seconds on the monotonic clock.
double monotonic_s();
// Nanoseconds on the monotonic clock (TIMESYNC's tc1/ts1).
std::int64_t monotonic_ns();
// Milliseconds on the monotonic clock, wrapped to 32 bits as in time_boot_ms:
// ms32_of_ns(monotonic_ns()), so a TIMESYNC tc1 / 1e6 and a time_boot_ms
// are the same clock (the stamp truncated to the millisecond below).
std::uint32_t monotonic_ms32();
constexpr std::uint32_t ms32_of_ns(std::int64_t ns) { return static_cast<std::uint32_t>(ns / 1000000); }
// a - b in seconds for two 32-bit millisecond stamps, assuming |a - b| < 24 days.
double ms32_difference_s(std::uint32_t a, std::uint32_t b);
// Sleeps until the monotonic clock reads t_s (returns at once if past).
void sleep_until_s(double t_s);
// As sleep_until_s, but a signal ends the wait early (false); the caller
// checks its stop flag. True when t_s was reached.
bool sleep_until_s_or_signal(double t_s);

}  // namespace reckon::link
