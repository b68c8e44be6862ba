#pragma once
// Delay lines and sample-and-hold (issue 5 item 1).
//
// DelayLine: a signal sampled on a regular grid t_k = t0 + k dt (k = 0, 1,
// ...) and read back at any earlier time, either linearly interpolated
// between samples (a continuous transport delay of a sampled signal; exact
// for ramps) or held (the latest sample at or before the time, i.e. a delayed
// sample stream). Before the first sample the initial value is returned.
// Storage is a ring allocated once at construction: push/read never allocate.
//
// FrameDelay: the thesis's video buffer (Section 5.1.2): a signal updated
// once per display frame comes out N frames later, N x 33.3 ms at 30 Hz.
//
// SampleHold: holds a value between updates.
#include <cstddef>
#include <vector>

namespace reckon::sim {

enum class DelayInterpolation { linear, hold };
struct GridPoint;

class DelayLine {
 public:
  DelayLine() = default;
  // dt_s: sample period; max_delay_s: the largest delay that will be read.
  // InputError for non-positive dt or negative/non-finite max delay.
  DelayLine(double dt_s, double max_delay_s, double initial = 0.0, double t0_s = 0.0,
            DelayInterpolation mode = DelayInterpolation::linear);
  void reset(double initial = 0.0);
  // Appends the sample for the next grid time.
  void push(double value) {
    buf_[static_cast<std::size_t>(count_ & mask_)] = value;
    ++count_;
  }
  // Signal value at time t_s (<= time of the last sample). Times before the
  // oldest retained sample return that sample (the capacity covers
  // max_delay_s behind the newest sample).
  double value_at(double t_s) const;  // inline below: it is on the step loop's path
  // value_at in two halves, for lines that share one grid (same dt, t0,
  // capacity and number of samples pushed): locate once, read each line.
  GridPoint locate(double t_s) const;
  double value(const GridPoint& g) const;
  // Time of the newest sample (t0 - dt before any push).
  double last_time_s() const { return t0_ + (static_cast<double>(count_) - 1.0) * dt_; }
  double dt_s() const { return dt_; }
  std::size_t capacity() const { return buf_.size(); }

 private:
  std::vector<double> buf_;
  double dt_ = 1.0, t0_ = 0.0, initial_ = 0.0;
  long long count_ = 0;
  long long mask_ = 0;  // capacity - 1 (capacity is a power of two)
  DelayInterpolation mode_ = DelayInterpolation::linear;
};

// Where a read falls on a sample grid: before the first sample (the
// initial value), on sample k0, or between k0 and k1 with weight f.
struct GridPoint {
  enum Kind { initial, sample, between } kind = initial;
  long long k0 = 0, k1 = 0;
  double f = 0.0;
};

// The read of DelayLine::value_at at grid position x = (t - t0) / dt, for
// samples 0..count-1 of which the last `capacity` are held. Shared with
// reads of a plain array (the engine's after-run RMSTE pass) and with
// several lines on one grid (the three downlink channels), so that all give
// the same numbers.
[[gnu::always_inline]] inline GridPoint locate_on_grid(double x, long long count, long long capacity, bool hold) {
  GridPoint g;
  if (count == 0) return g;
  // A hair below an integer through rounding counts as that integer.
  if (x < -1e-9) return g;
  const auto k = static_cast<long long>(x + 1e-9);  // >= 0 here
  g.kind = GridPoint::sample;
  if (k >= count - 1) {
    g.k0 = count - 1;
    return g;
  }
  double f = x - static_cast<double>(k);
  if (f < 0) f = 0;
  // Older than the ring holds: the oldest retained sample (k + 1 clamped
  // the same way).
  const long long oldest = count - capacity;
  g.k0 = k < oldest ? oldest : k;
  if (hold || f < 1e-9) return g;
  g.kind = GridPoint::between;
  g.k1 = k + 1 < oldest ? oldest : k + 1;
  g.f = f;
  return g;
}

// The value at a located point; at(k) returns sample k.
template <class At>
[[gnu::always_inline]] inline double value_on_grid(const GridPoint& g, double initial, const At& at) {
  if (g.kind == GridPoint::initial) return initial;
  const double a = at(g.k0);
  if (g.kind == GridPoint::sample) return a;
  return a + g.f * (at(g.k1) - a);
}

inline GridPoint DelayLine::locate(double t_s) const {
  return locate_on_grid((t_s - t0_) / dt_, count_, static_cast<long long>(buf_.size()), mode_ == DelayInterpolation::hold);
}

inline double DelayLine::value(const GridPoint& g) const {
  return value_on_grid(g, initial_, [this](long long k) { return buf_[static_cast<std::size_t>(k & mask_)]; });
}

inline double DelayLine::value_at(double t_s) const { return value(locate(t_s)); }

class FrameDelay {
 public:
  explicit FrameDelay(int frames = 0, double initial = 0.0);
  void reset(double initial = 0.0);
  // Pushes this frame's value, returns the one pushed `frames` frames ago.
  double step(double value);
  int frames() const { return static_cast<int>(buf_.size()) - 1; }

 private:
  std::vector<double> buf_;
  std::size_t head_ = 0;
};

// Number of frames nearest to delay_s at frame period frame_s (>= 0).
int frames_for_delay(double delay_s, double frame_s);

class SampleHold {
 public:
  explicit SampleHold(double initial = 0.0) : v_(initial) {}
  void set(double v) { v_ = v; }
  double get() const { return v_; }

 private:
  double v_;
};

}  // namespace reckon::sim
