#include "link/latency.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace reckon::link {

LatencyEstimator::LatencyEstimator(double gain) : gain_(gain) {
  if (!(gain > 0.0 && gain <= 1.0)) throw InputError("gain", format_number(gain), "must be in (0, 1]");
}

void LatencyEstimator::add(double tx_s, double rx_s) { add_transit(rx_s - tx_s); }

void LatencyEstimator::add_transit(double transit_s) {
  if (n_ == 0) {
    smoothed_ = min_ = max_ = transit_s;
  } else {
    jitter_ += gain_ * (std::abs(transit_s - last_) - jitter_);
    smoothed_ += gain_ * (transit_s - smoothed_);
    min_ = std::min(min_, transit_s);
    max_ = std::max(max_, transit_s);
  }
  last_ = transit_s;
  sum_ += transit_s;
  ++n_;
}

}  // namespace reckon::link
