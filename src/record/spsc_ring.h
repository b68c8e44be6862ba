#pragma once
// The hand-over from the real-time thread to the writer: a single-producer,
// single-consumer ring of fixed capacity, allocated once. push() is a copy
// into a slot and one release store; it never allocates, locks or waits, and
// says false when the ring is full. The consumer reads a batch in place and
// frees it only after the batch is committed (release(n)), so a failed
// commit leaves the batch where it was, to be retried.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/error.h"

namespace reckon::record {

template <class T>
class SpscRing {
 public:
  // capacity: rounded up to a power of two (index arithmetic by mask).
  explicit SpscRing(std::size_t capacity) {
    std::size_t n = 1;
    while (n < capacity) n <<= 1;
    slots_.resize(n);
    mask_ = n - 1;
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t capacity() const { return mask_ + 1; }

  // Producer thread only.
  bool push(const T& v) {
    const auto h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) > mask_) return false;
    slots_[h & mask_] = v;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }

  // Consumer thread only: the items ready now are [begin, end) in the
  // running count; at(i) reads item i (begin <= i < end).
  std::uint64_t begin() const { return tail_.load(std::memory_order_relaxed); }
  std::uint64_t end() const { return head_.load(std::memory_order_acquire); }
  const T& at(std::uint64_t i) const { return slots_[i & mask_]; }
  // Frees items up to (not including) `upto`, after they were committed.
  void release(std::uint64_t upto) {
    RECKON_DEMAND(upto >= begin() && upto <= end(), "ring release beyond what was pushed");
    tail_.store(upto, std::memory_order_release);
  }

  // Either thread: items pushed and not yet released (a snapshot).
  std::size_t size() const {
    return static_cast<std::size_t>(head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire));
  }

 private:
  // Head and tail on their own cache lines, so producer and consumer do not
  // share one (false sharing would make every push a cache miss).
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  alignas(64) std::vector<T> slots_;
  std::size_t mask_ = 0;
};

}  // namespace reckon::record
