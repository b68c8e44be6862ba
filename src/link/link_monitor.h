#pragma once
// Dead-link detection and the last good sample. A consumer (the predictor,
// the display) asks the monitor each frame: while the link is alive it gets
// the newest sample; once nothing has arrived for `timeout_s` the state is
// "lost" and the last good sample is held, never extrapolated from silence.
#include <optional>
#include <string_view>

#include "common/error.h"

namespace reckon::link {

enum class LinkState { waiting, alive, lost };
std::string_view to_string(LinkState s);  // "waiting", "alive", "link lost"

// Default: lost after 0.3 s of silence (39 missed frames at 130 Hz), which,
// polled at 100 Hz or faster, reports a dead link within 0.5 s.
inline constexpr double kDefaultLinkTimeout_s = 0.3;

template <class Sample>
class LinkMonitor {
 public:
  explicit LinkMonitor(double timeout_s = kDefaultLinkTimeout_s) : timeout_s_(timeout_s) {
    if (!(timeout_s > 0.0) || !(timeout_s < 1e6))
      throw InputError("link_timeout_s", format_number(timeout_s), "must be positive and finite");
  }

  void on_sample(const Sample& s, double rx_time_s) {
    last_ = s;
    last_rx_s_ = rx_time_s;
    if (state_ == LinkState::lost) ++recoveries_;
    state_ = LinkState::alive;
  }

  // Call with the current time; moves alive -> lost after the timeout.
  LinkState update(double now_s) {
    if (state_ == LinkState::alive && now_s - last_rx_s_ > timeout_s_) {
      state_ = LinkState::lost;
      lost_at_s_ = last_rx_s_ + timeout_s_;
      ++losses_;
    }
    return state_;
  }

  LinkState state() const { return state_; }
  // The newest good sample (held while the link is lost); empty while waiting.
  const std::optional<Sample>& last_good() const { return last_; }
  double last_rx_s() const { return last_rx_s_; }
  double silence_s(double now_s) const { return last_ ? now_s - last_rx_s_ : 0.0; }
  int losses() const { return losses_; }
  int recoveries() const { return recoveries_; }
  double timeout_s() const { return timeout_s_; }

 private:
  double timeout_s_;
  LinkState state_ = LinkState::waiting;
  std::optional<Sample> last_;
  double last_rx_s_ = 0.0, lost_at_s_ = 0.0;
  int losses_ = 0, recoveries_ = 0;
};

}  // namespace reckon::link
