#pragma once
// The station side of the MAVLink TIMESYNC exchange: the vehicle clock's
// offset from the station clock and the round trip of the link, so that the
// latency of every telemetry sample is measured rather than assumed.
//
// One exchange (the NTP on-wire calculation, RFC 5905 section 8, with the
// vehicle's receive and send times taken as one instant tc1):
//
//   station sends    request  tc1 = 0, ts1 = t_tx        (station clock, ns)
//   vehicle answers  reply    tc1 = t_v, ts1 = t_tx      (vehicle clock, ns)
//   station receives reply at t_rx                       (station clock)
//
//   round trip  rtt    = t_rx - t_tx              = d_up + d_down
//   offset      theta  = t_v - (t_tx + rtt / 2)   (vehicle minus station)
//
// With uplink delay d_up and downlink delay d_down the error of theta is
// exactly (d_up - d_down) / 2: a symmetric link gives the offset exactly, an
// asymmetric one cannot be told from an offset (the limit of every two-way
// time transfer), and |error| <= rtt / 2 always. So the estimate is the
// offset of the exchange with the smallest round trip among the last
// `window` replies: the least-delayed exchange has the smallest bound, and
// jitter (queueing, a polling vehicle) only ever adds delay.
//
// A telemetry sample stamped t_v on the vehicle's clock and received at
// t_rx is then `t_rx - to_local_s(t_v)` old: ATTITUDE's time_boot_ms maps
// through boot_ms_to_local_s, which also undoes its 32-bit wrap. Through the
// (d_up - d_down)/2 limit, that latency reads d_down + (d_up - d_down)/2 =
// rtt/2 whenever the answers travel the telemetry's path: a relay delaying
// only the downlink by D shows D/2. Where both ends share one clock (a
// vehicle on this host: CLOCK_MONOTONIC), the true offset is 0 and arrival
// minus stamp is the one-way delay itself.
//
// Not modelled: the drift between the two clocks (tens of ppm for crystals,
// under 1 ms over a 16-reply window at 2 Hz). A step of the vehicle clock
// (a reboot) is detected: an exchange whose offset no delay can explain
// (it differs from the estimate by more than both bounds plus 10 ms)
// restarts the window.
//
// Times are seconds on the station's monotonic clock (link/clock.h) in the
// API and nanoseconds on the wire; no allocation after construction.
#include <cstdint>
#include <optional>
#include <vector>

#include "link/typed_messages.h"

namespace reckon::link {

struct ClockSyncOptions {
  double rate_hz = 2.0;            // requests per second once synced
  double unsynced_rate_hz = 10.0;  // requests per second until synced
  int window = 16;                 // replies the minimum-round-trip pick looks over
  int replies_to_sync = 4;         // accepted replies in the window before synced()
  // Throws InputError naming the field ("clock_sync.window", ...) and value:
  // rates must be positive and finite (at most 1000 Hz), window in [1, 1024],
  // replies_to_sync in [1, window].
  void validate() const;
};

// What on_reply accepted and refused.
struct ClockSyncCounts {
  std::uint64_t requests = 0;             // make_request calls
  std::uint64_t accepted = 0;
  std::uint64_t unmatched = 0;            // ts1 echoes no open request of ours (another's, a duplicate, garbage)
  std::uint64_t not_a_reply = 0;          // tc1 == 0: a request, not an answer
  std::uint64_t negative_round_trip = 0;  // "arrived" before it was sent
  std::uint64_t out_of_range = 0;         // tc1 - ts1 does not fit 64 bits
  std::uint64_t clock_steps = 0;          // vehicle clock jumps that restarted the window
  std::uint64_t refused() const { return unmatched + not_a_reply + negative_round_trip + out_of_range; }
};

class ClockSync {
 public:
  // Throws InputError (see ClockSyncOptions::validate).
  explicit ClockSync(const ClockSyncOptions& options = {});

  // Whether a request should go out at now_s: always before the first, then
  // every 1/unsynced_rate_hz until synced and every 1/rate_hz after.
  bool due(double now_s) const;
  // A request stamped now_s (ts1 = now_s in ns, strictly increasing; tc1 = 0,
  // targets 0 = broadcast: set them to address one vehicle). Remembered so
  // that its reply can be matched; the oldest of 2 * window + 16 open
  // requests is forgotten when a newer one needs its place (lost replies).
  TimeSync make_request(double now_s);
  // One received TIMESYNC, arrived at rx_s. True if it answered an open
  // request and entered the estimate; false (counted in counts()) if tc1 == 0,
  // ts1 matches no open request (each request is answered once), the round
  // trip is negative or tc1 - ts1 overflows.
  bool on_reply(const TimeSync& reply, double rx_s);

  // At least replies_to_sync accepted replies since the start (or the last
  // clock step).
  bool synced() const { return static_cast<int>(size_) >= options_.replies_to_sync; }
  // The estimate, vehicle clock minus station clock, s; the round trip
  // smoothed (exponential, gain 1/8 as RFC 6298's SRTT), the smallest in the
  // window, the last. RECKON_DEMAND(synced()): ask synced() first.
  double offset_s() const;
  double round_trip_s() const;
  double min_round_trip_s() const;
  double last_round_trip_s() const;
  // A vehicle time (s on the vehicle's clock, tc1's time base) on the
  // station's clock. RECKON_DEMAND(synced()).
  double to_local_s(double vehicle_time_s) const;
  // A vehicle time_boot_ms (32-bit, wraps every 49.7 days) on the station's
  // clock, unwrapped against the last reply's tc1: exact while the stamp is
  // within 24.8 days of it. RECKON_DEMAND(synced()).
  double boot_ms_to_local_s(std::uint32_t time_boot_ms) const;

  const ClockSyncCounts& counts() const { return counts_; }
  const ClockSyncOptions& options() const { return options_; }

 private:
  struct Exchange {
    std::int64_t rtt_ns;
    std::int64_t offset_ns;
  };
  struct Open {
    std::int64_t ts1;
    bool open;
  };
  const Exchange& best() const;  // smallest round trip in the window
  void restart_window();

  ClockSyncOptions options_;
  std::vector<Open> open_;          // ring of requests awaiting replies
  std::size_t open_next_ = 0;
  std::vector<Exchange> window_;    // ring of the last accepted exchanges
  std::size_t window_next_ = 0, size_ = 0;
  bool requested_ = false;
  double last_request_s_ = 0.0;
  std::int64_t last_ts1_ = 0;
  std::int64_t last_tc1_ = 0, last_rtt_ns_ = 0;
  double smoothed_rtt_s_ = 0.0;
  ClockSyncCounts counts_;
};

// The vehicle side: the answer to a received TIMESYNC message, or nothing
// when it is not a request (tc1 != 0: another responder's answer) or is
// addressed to another system or component (a target of 0 is a broadcast).
// The answer carries tc1 = now_ns (the responder's clock; 1 if that reads
// exactly 0, which would look like a request), ts1 echoed, and the
// requester's sysid/compid (the header of `received`) as its targets, as
// common.xml asks. Throws InputError if `received` is not a TIMESYNC.
std::optional<TimeSync> answer_timesync(const Message& received, std::int64_t now_ns, std::uint8_t own_sysid,
                                        std::uint8_t own_compid);

}  // namespace reckon::link
