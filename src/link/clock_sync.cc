#include "link/clock_sync.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "common/error.h"

namespace reckon::link {
namespace {

constexpr double kNs = 1e-9;
// Offsets that no link delay explains beyond this are a clock step.
constexpr std::int64_t kStepSlack_ns = 10'000'000;

void check_rate(const char* field, double v) {
  if (!(v > 0.0) || !(v <= 1000.0)) throw InputError(field, format_number(v), "must be in (0, 1000] Hz");
}

std::int64_t to_ns(double t_s) { return std::llround(t_s * 1e9); }

}  // namespace

void ClockSyncOptions::validate() const {
  check_rate("clock_sync.rate_hz", rate_hz);
  check_rate("clock_sync.unsynced_rate_hz", unsynced_rate_hz);
  if (window < 1 || window > 1024)
    throw InputError("clock_sync.window", std::to_string(window), "must be in [1, 1024] replies");
  if (replies_to_sync < 1 || replies_to_sync > window)
    throw InputError("clock_sync.replies_to_sync", std::to_string(replies_to_sync),
                     "must be in [1, window = " + std::to_string(window) + "]");
}

ClockSync::ClockSync(const ClockSyncOptions& options) : options_(options) {
  options_.validate();
  open_.assign(static_cast<std::size_t>(2 * options_.window + 16), Open{0, false});
  window_.assign(static_cast<std::size_t>(options_.window), Exchange{0, 0});
}

bool ClockSync::due(double now_s) const {
  if (!requested_) return true;
  const double rate = synced() ? options_.rate_hz : options_.unsynced_rate_hz;
  return now_s - last_request_s_ >= 1.0 / rate;
}

TimeSync ClockSync::make_request(double now_s) {
  RECKON_DEMAND(std::isfinite(now_s) && std::abs(now_s) < 9e9, "make_request: now_s is not a clock reading");
  std::int64_t ts1 = to_ns(now_s);
  // Distinct stamps, so that every reply names exactly one request.
  if (requested_ && ts1 <= last_ts1_) ts1 = last_ts1_ + 1;
  last_ts1_ = ts1;
  requested_ = true;
  last_request_s_ = now_s;
  open_[open_next_] = {ts1, true};
  open_next_ = (open_next_ + 1) % open_.size();
  ++counts_.requests;
  return TimeSync{0, ts1, 0, 0};
}

bool ClockSync::on_reply(const TimeSync& reply, double rx_s) {
  RECKON_DEMAND(std::isfinite(rx_s) && std::abs(rx_s) < 9e9, "on_reply: rx_s is not a clock reading");
  if (reply.tc1 == 0) {
    ++counts_.not_a_reply;
    return false;
  }
  Open* request = nullptr;
  for (auto& o : open_)
    if (o.open && o.ts1 == reply.ts1) request = &o;
  if (!request) {
    ++counts_.unmatched;
    return false;
  }
  const std::int64_t rtt_ns = to_ns(rx_s) - reply.ts1;
  if (rtt_ns < 0) {
    ++counts_.negative_round_trip;
    return false;
  }
  std::int64_t vehicle_minus_tx = 0;
  if (__builtin_sub_overflow(reply.tc1, reply.ts1, &vehicle_minus_tx)) {
    ++counts_.out_of_range;
    return false;
  }
  request->open = false;  // answered: a duplicate of this reply is refused
  const Exchange e{rtt_ns, vehicle_minus_tx - rtt_ns / 2};

  if (size_ > 0) {
    const Exchange& b = best();
    const std::int64_t bound = (e.rtt_ns + b.rtt_ns) / 2 + kStepSlack_ns;
    std::int64_t change = 0;
    if (__builtin_sub_overflow(e.offset_ns, b.offset_ns, &change) || change > bound || change < -bound) {
      ++counts_.clock_steps;
      restart_window();
    }
  }
  window_[window_next_] = e;
  window_next_ = (window_next_ + 1) % window_.size();
  if (size_ < window_.size()) ++size_;

  const double rtt_s = static_cast<double>(rtt_ns) * kNs;
  smoothed_rtt_s_ = counts_.accepted == 0 ? rtt_s : smoothed_rtt_s_ + (rtt_s - smoothed_rtt_s_) / 8.0;
  last_rtt_ns_ = rtt_ns;
  last_tc1_ = reply.tc1;
  ++counts_.accepted;
  return true;
}

void ClockSync::restart_window() {
  size_ = 0;
  window_next_ = 0;
}

const ClockSync::Exchange& ClockSync::best() const {
  // The window holds the newest size_ entries, ending just before window_next_.
  const std::size_t n = window_.size();
  const Exchange* b = nullptr;
  for (std::size_t k = 0; k < size_; ++k) {
    const Exchange& e = window_[(window_next_ + n - 1 - k) % n];
    if (!b || e.rtt_ns < b->rtt_ns) b = &e;  // ties: the newest
  }
  RECKON_DEMAND(b != nullptr, "ClockSync: estimate asked for before any reply");
  return *b;
}

double ClockSync::offset_s() const {
  RECKON_DEMAND(synced(), "ClockSync::offset_s before synced()");
  return static_cast<double>(best().offset_ns) * kNs;
}

double ClockSync::round_trip_s() const {
  RECKON_DEMAND(synced(), "ClockSync::round_trip_s before synced()");
  return smoothed_rtt_s_;
}

double ClockSync::min_round_trip_s() const {
  RECKON_DEMAND(synced(), "ClockSync::min_round_trip_s before synced()");
  return static_cast<double>(best().rtt_ns) * kNs;
}

double ClockSync::last_round_trip_s() const {
  RECKON_DEMAND(synced(), "ClockSync::last_round_trip_s before synced()");
  return static_cast<double>(last_rtt_ns_) * kNs;
}

double ClockSync::to_local_s(double vehicle_time_s) const { return vehicle_time_s - offset_s(); }

double ClockSync::boot_ms_to_local_s(std::uint32_t time_boot_ms) const {
  RECKON_DEMAND(synced(), "ClockSync::boot_ms_to_local_s before synced()");
  // The full millisecond count nearest the vehicle's time at the last reply.
  const std::int64_t ref_ms = last_tc1_ / 1'000'000;
  const auto delta = static_cast<std::int32_t>(time_boot_ms - static_cast<std::uint32_t>(ref_ms));
  const std::int64_t vehicle_ns = (ref_ms + delta) * 1'000'000;
  return static_cast<double>(vehicle_ns - best().offset_ns) * kNs;
}

std::optional<TimeSync> answer_timesync(const Message& received, std::int64_t now_ns, std::uint8_t own_sysid,
                                        std::uint8_t own_compid) {
  const TimeSync t = to_timesync(received);
  if (t.tc1 != 0) return std::nullopt;
  if ((t.target_system != 0 && t.target_system != own_sysid) ||
      (t.target_component != 0 && t.target_component != own_compid))
    return std::nullopt;
  return TimeSync{now_ns != 0 ? now_ns : 1, t.ts1, received.sysid, received.compid};
}

}  // namespace reckon::link
