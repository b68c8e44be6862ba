#pragma once
// The thesis's added delay (Appendix C.4.1): each digitised video frame is
// tagged with the telemetry sampled right after it, and frame and data are
// held together for N display frames (N x 33.3 ms at 30 Hz) before the HUD
// shows them. So the picture and the theta_D drawn over it are always of the
// same moment, and the delay is exact in frames.
//
// One push() per display frame: the frame pushed at display frame k comes
// out of the push at display frame k + N (nothing comes out for k < N; N = 0
// gives the frame back at once). When no new video frame has arrived the
// loop pushes the last one again, as a frame grabber repeats its buffer.
//
// N + 1 slots are allocated up front at the video's size; a push copies into
// a slot, so nothing is allocated per frame while the size stays the same
// (a stream that changes its size reallocates that slot once).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/error.h"
#include "station/video_source.h"

namespace reckon::station {

template <class Telemetry>
struct DelayedFrame {
  VideoFrame video;         // the picture and its arrival time stamp
  Telemetry telemetry{};    // the data tagged to it on arrival
  long display_frame = -1;  // the display frame it was pushed at
};

template <class Telemetry>
class FrameDelayBuffer {
 public:
  // InputError for a negative N or a size below 1 pixel.
  FrameDelayBuffer(int delay_frames, int width_px, int height_px) : delay_(delay_frames) {
    if (delay_frames < 0)
      throw InputError("delay_frames", std::to_string(delay_frames), "the added delay is a whole number of frames >= 0");
    if (width_px < 1 || height_px < 1)
      throw InputError("video size", std::to_string(width_px) + "x" + std::to_string(height_px), "must be at least 1x1");
    slots_.resize(static_cast<std::size_t>(delay_frames) + 1);
    for (auto& s : slots_) {
      s.video.image.width = width_px;
      s.video.image.height = height_px;
      s.video.image.rgb.assign(3 * static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px), 0);
    }
  }

  int delay_frames() const { return delay_; }
  long frames_pushed() const { return pushed_; }

  // Stores this display frame's video and telemetry; returns the pair
  // pushed N display frames ago (nullptr while fewer than N + 1 have been
  // pushed). The pointer is valid until the next push.
  const DelayedFrame<Telemetry>* push(const VideoFrame& video, const Telemetry& telemetry) {
    const RgbImage& image = video.image;
    RECKON_DEMAND(image.rgb.size() == 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height),
                  "an RgbImage holds 3 bytes per pixel");
    const long k = pushed_++;
    DelayedFrame<Telemetry>& in = slot(k);
    RgbImage& held = in.video.image;
    held.width = image.width;
    held.height = image.height;
    held.rgb.resize(image.rgb.size());  // no allocation at an unchanged size
    std::copy(image.rgb.begin(), image.rgb.end(), held.rgb.begin());
    in.video.arrival_s = video.arrival_s;
    in.telemetry = telemetry;
    in.display_frame = k;
    if (k < delay_) return nullptr;
    return &slot(k - delay_);
  }

 private:
  DelayedFrame<Telemetry>& slot(long k) { return slots_[static_cast<std::size_t>(k % static_cast<long>(slots_.size()))]; }

  int delay_;
  long pushed_ = 0;
  std::vector<DelayedFrame<Telemetry>> slots_;
};

}  // namespace reckon::station
