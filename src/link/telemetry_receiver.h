#pragma once
// The ground station's end of the downlink, per display frame: the newest
// telemetry sample that has arrived, its time stamp and age, whether a frame
// got a newer sample (fresh) or not (stale), and the link state through
// LinkMonitor (lost after its timeout of silence, alive again at the next
// sample). The same object serves the batch simulation (sim/engine.h feeds
// it the arrivals of its emulated downlink) and a real-time station (fed
// from the UDP socket as datagrams arrive).
//
// Time stamps decide, not arrival order: a sample no newer than the newest
// one (overtaken on the link, or a duplicate) is discarded, as a station
// does. A stale frame's consumer holds its last good state
// (compensate::StationFrame::fresh); a lost link freezes the display.
#include <cstdint>

#include "link/link_monitor.h"

namespace reckon::link {

template <class Sample>
class TelemetryReceiver {
 public:
  // InputError unless link_timeout_s is positive and finite (LinkMonitor).
  explicit TelemetryReceiver(double link_timeout_s = kDefaultLinkTimeout_s) : monitor_(link_timeout_s) {}

  // Forgets every sample and count (a new run); no allocation.
  void reset() { *this = TelemetryReceiver(monitor_.timeout_s()); }

  // One arrival: `stamp_s` the sender's time stamp (on the receiver's clock,
  // offset corrected), `rx_s` the arrival time. Any time between frames, in
  // any order. False when the sample is not newer than the newest (discarded).
  bool on_arrival(double stamp_s, double rx_s, const Sample& sample) {
    if (has_sample() && !(stamp_s > newest_stamp_s_)) {
      ++overtaken_;
      return false;
    }
    newest_stamp_s_ = stamp_s;
    fresh_ = true;
    monitor_.on_sample(sample, rx_s);
    return true;
  }

  struct Frame {
    bool fresh = false;  // a newer sample arrived since the last frame
    LinkState state = LinkState::waiting;
  };
  // At each display frame, after the arrivals up to `now_s`: fresh or stale,
  // and the link state (lost once now_s - newest arrival > timeout).
  Frame on_frame(double now_s) {
    Frame f{fresh_, monitor_.update(now_s)};
    fresh_ = false;
    ++frames_;
    if (!f.fresh) ++stale_frames_;
    return f;
  }

  bool has_sample() const { return monitor_.last_good().has_value(); }
  // The newest sample (held while stale or lost); has_sample() first.
  const Sample& newest() const { return *monitor_.last_good(); }
  double newest_stamp_s() const { return newest_stamp_s_; }
  double newest_rx_s() const { return monitor_.last_rx_s(); }
  // How old the newest sample's data is at now_s (now - its time stamp).
  double age_s(double now_s) const { return now_s - newest_stamp_s_; }
  bool lost() const { return monitor_.state() == LinkState::lost; }

  std::int64_t frames() const { return frames_; }
  std::int64_t stale_frames() const { return stale_frames_; }  // frames without a newer sample
  std::int64_t overtaken() const { return overtaken_; }        // arrivals discarded as not newer
  int losses() const { return monitor_.losses(); }             // alive -> lost transitions
  const LinkMonitor<Sample>& monitor() const { return monitor_; }

 private:
  LinkMonitor<Sample> monitor_;
  double newest_stamp_s_ = 0.0;
  bool fresh_ = false;
  std::int64_t frames_ = 0, stale_frames_ = 0, overtaken_ = 0;
};

}  // namespace reckon::link
