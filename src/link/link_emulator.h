#pragma once
// An imperfect link between two points, in process: each item pushed is
// delivered after the profile's delay plus Gaussian jitter, possibly lost or
// duplicated, with arrival times optionally quantised to frame boundaries.
// Without `reorder` the link is FIFO (an item never overtakes an earlier
// one, as through a queue); with it, jitter may swap items.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "link/delay_profile.h"

namespace reckon::link {

struct EmulationConfig {
  DelayProfile delay;
  double jitter_s = 0.0;   // standard deviation of the added Gaussian delay
  double quantum_s = 0.0;  // > 0: deliveries happen on multiples of this frame time
  double loss = 0.0;       // probability an item is dropped
  double duplicate = 0.0;  // probability an item is delivered twice
  bool reorder = false;
  std::uint64_t seed = 1;
  // Items held at once; a push beyond it is dropped and counted (overflowed).
  // Unbounded in process (the simulation pops as it pushes); the relay sets
  // kRelayMaxInFlight so a flood into a long delay stays within memory.
  std::size_t max_in_flight = std::numeric_limits<std::size_t>::max();
  // Throws InputError naming the offending field.
  void validate() const;
};

struct EmulationStats {
  std::uint64_t pushed = 0, lost = 0, duplicated = 0, delivered = 0, reordered = 0, overflowed = 0;
};

template <class T>
class LinkEmulator {
 public:
  // Times are seconds on any clock; the delay profile's time 0 is start_s.
  explicit LinkEmulator(EmulationConfig cfg, double start_s = 0.0)
      : cfg_(std::move(cfg)), start_s_(start_s), rng_(cfg_.seed) {
    cfg_.validate();
    queue_.reserve(256);
  }

  void push(const T& item, double now_s) {
    const std::uint64_t index = stats_.pushed++;
    if (cfg_.loss > 0 && uniform_(rng_) < cfg_.loss) {
      ++stats_.lost;
      return;
    }
    if (queue_.size() >= cfg_.max_in_flight) {
      ++stats_.overflowed;
      return;
    }
    schedule(item, now_s, index);
    if (cfg_.duplicate > 0 && uniform_(rng_) < cfg_.duplicate && queue_.size() < cfg_.max_in_flight) {
      ++stats_.duplicated;
      schedule(item, now_s, index);
    }
  }

  // The next item due at or before now_s, oldest due time first.
  bool pop(double now_s, T& out) {
    if (queue_.empty() || queue_.front().due_s > now_s) return false;
    std::pop_heap(queue_.begin(), queue_.end(), Later{});
    Pending p = std::move(queue_.back());
    queue_.pop_back();
    if (delivered_any_ && p.index < max_index_delivered_) ++stats_.reordered;
    max_index_delivered_ = std::max(max_index_delivered_, p.index);
    delivered_any_ = true;
    ++stats_.delivered;
    out = std::move(p.item);
    return true;
  }

  std::optional<double> next_due_s() const {
    if (queue_.empty()) return std::nullopt;
    return queue_.front().due_s;
  }
  std::size_t in_flight() const { return queue_.size(); }
  const EmulationStats& stats() const { return stats_; }
  const EmulationConfig& config() const { return cfg_; }
  // The delay (without jitter and quantisation) an item sent now would get.
  double nominal_delay_s(double now_s) const { return cfg_.delay.at(now_s - start_s_); }

 private:
  struct Pending {
    double due_s;
    std::uint64_t order;  // tie-break: equal due times keep push order
    std::uint64_t index;
    T item;
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const {
      return a.due_s != b.due_s ? a.due_s > b.due_s : a.order > b.order;
    }
  };

  void schedule(const T& item, double now_s, std::uint64_t index) {
    double d = cfg_.delay.at(now_s - start_s_);
    if (cfg_.jitter_s > 0) d = std::max(0.0, d + cfg_.jitter_s * normal_(rng_));  // cannot arrive before sent
    double due = now_s + d;
    if (cfg_.quantum_s > 0) due = start_s_ + std::ceil((due - start_s_) / cfg_.quantum_s - 1e-9) * cfg_.quantum_s;
    if (!cfg_.reorder) {
      due = std::max(due, last_due_s_);
      last_due_s_ = due;
    }
    queue_.push_back(Pending{due, order_++, index, item});
    std::push_heap(queue_.begin(), queue_.end(), Later{});
  }

  EmulationConfig cfg_;
  double start_s_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Pending> queue_;
  std::uint64_t order_ = 0, max_index_delivered_ = 0;
  bool delivered_any_ = false;
  double last_due_s_ = -1e300;
  EmulationStats stats_;
};

}  // namespace reckon::link
