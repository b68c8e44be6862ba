#pragma once
// One-way latency and jitter from time stamps. Each sample is a transit time
// (arrival minus the sender's stamp, on a shared clock or corrected by a known
// offset). Jitter is the RFC 3550 interarrival jitter: J += (|D| - J)/16 with
// D the change in transit time between consecutive samples. The smoothed
// latency is an exponential average with the same 1/16 gain, which is what a
// predictor that follows the measured delay should use.
#include <cstdint>

namespace reckon::link {

class LatencyEstimator {
 public:
  // gain: weight of a new sample in the smoothed latency and the jitter.
  // Throws InputError unless 0 < gain <= 1.
  explicit LatencyEstimator(double gain = 1.0 / 16.0);

  // tx_s: the sender's time stamp, rx_s: arrival, both seconds on the same clock.
  void add(double tx_s, double rx_s);
  void add_transit(double transit_s);

  std::uint64_t count() const { return n_; }
  double last_s() const { return last_; }
  double smoothed_s() const { return smoothed_; }
  double jitter_s() const { return jitter_; }
  double min_s() const { return min_; }
  double max_s() const { return max_; }
  double mean_s() const { return n_ ? sum_ / static_cast<double>(n_) : 0.0; }

 private:
  double gain_;
  std::uint64_t n_ = 0;
  double last_ = 0, smoothed_ = 0, jitter_ = 0, min_ = 0, max_ = 0, sum_ = 0;
};

}  // namespace reckon::link
