#pragma once
// The hand-over of display frames from the loop thread to the display
// thread: the newest frame only (a display that falls behind skips frames,
// which then count as missed), under a mutex held for a copy of a few
// hundred bytes.
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "station/display_frame.h"

namespace reckon::station {

class FramePipe : public FrameSink {
 public:
  void on_frame(const DisplayFrame& f) override {
    {
      std::lock_guard lock(m_);
      if (has_new_) ++overwritten_;
      frame_ = f;
      has_new_ = true;
    }
    cv_.notify_one();
  }
  // Waits up to timeout_s for a frame not taken yet; false on timeout or
  // after close().
  bool take(DisplayFrame& out, double timeout_s) {
    std::unique_lock lock(m_);
    cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return has_new_ || closed_; });
    if (!has_new_) return false;
    out = frame_;
    has_new_ = false;
    busy_ = true;
    return true;
  }
  // The consumer is done with the frame it took (drawn and recorded).
  void done() {
    {
      std::lock_guard lock(m_);
      busy_ = false;
    }
    drained_cv_.notify_all();
  }
  // The producer waits until every frame handed over has been taken and
  // handled (before it ends a pass: the pass's last frames are recorded
  // first). False after timeout_s, or when the consumer has stopped.
  bool drain(double timeout_s) {
    std::unique_lock lock(m_);
    return drained_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                [&] { return (!has_new_ && !busy_) || consumer_gone_; }) && !consumer_gone_;
  }
  // The consumer will take no more frames (the window was closed).
  void consumer_gone() {
    {
      std::lock_guard lock(m_);
      consumer_gone_ = true;
    }
    drained_cv_.notify_all();
  }
  void close() {
    {
      std::lock_guard lock(m_);
      closed_ = true;
    }
    cv_.notify_one();
  }
  bool closed() const {
    std::lock_guard lock(m_);
    return closed_ && !has_new_;
  }
  long overwritten() const {
    std::lock_guard lock(m_);
    return overwritten_;
  }

 private:
  mutable std::mutex m_;
  std::condition_variable cv_, drained_cv_;
  DisplayFrame frame_;
  bool has_new_ = false, closed_ = false, busy_ = false, consumer_gone_ = false;
  long overwritten_ = 0;
};

}  // namespace reckon::station
