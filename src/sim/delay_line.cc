#include "sim/delay_line.h"

#include <cmath>

#include "common/error.h"

namespace reckon::sim {

DelayLine::DelayLine(double dt_s, double max_delay_s, double initial, double t0_s, DelayInterpolation mode)
    : dt_(dt_s), t0_(t0_s), initial_(initial), mode_(mode) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) throw InputError("delay line dt_s", format_number(dt_s), "must be > 0");
  if (!(max_delay_s >= 0) || !std::isfinite(max_delay_s))
    throw InputError("delay_s", format_number(max_delay_s), "must be finite and >= 0");
  const auto need = static_cast<std::size_t>(std::ceil(max_delay_s / dt_s)) + 3;
  std::size_t n = 4;
  while (n < need) n *= 2;
  buf_.assign(n, initial);
  mask_ = static_cast<long long>(n) - 1;
}

void DelayLine::reset(double initial) {
  initial_ = initial;
  count_ = 0;
  for (auto& v : buf_) v = initial;
}

FrameDelay::FrameDelay(int frames, double initial) {
  if (frames < 0) throw InputError("frames", std::to_string(frames), "must be >= 0");
  buf_.assign(static_cast<std::size_t>(frames) + 1, initial);
}

void FrameDelay::reset(double initial) {
  for (auto& v : buf_) v = initial;
  head_ = 0;
}

double FrameDelay::step(double value) {
  buf_[head_] = value;
  head_ = (head_ + 1) % buf_.size();
  return buf_[head_];  // the oldest: written `frames` steps ago
}

int frames_for_delay(double delay_s, double frame_s) {
  if (!(delay_s >= 0) || !std::isfinite(delay_s)) throw InputError("delay_s", format_number(delay_s), "must be >= 0");
  if (!(frame_s > 0)) throw InputError("frame_s", format_number(frame_s), "must be > 0");
  return static_cast<int>(std::lround(delay_s / frame_s));
}

}  // namespace reckon::sim
