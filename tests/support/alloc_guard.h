#pragma once
// Counts heap allocations made by one thread inside a scope, whatever
// allocates: operator new, and malloc/calloc/realloc/aligned_alloc/
// posix_memalign/memalign (Eigen::MatrixXd and every C library allocate
// through malloc, which a counting operator new never sees).
//
//   AllocationGuard guard;
//   sim.run(1);
//   EXPECT_EQ(guard.count(), 0);
//
// Link tests/support's reckon_alloc_guard (an object library: its
// definitions of malloc & co. must be in the executable to replace glibc's
// for every library loaded, as Drake's LimitMalloc does). Only the thread
// that made the guard is counted, so gtest's or a worker pool's other
// threads do not disturb a measurement. Guards nest: an inner guard's
// allocations also count in the outer one.
#include <cstdint>

namespace reckon::testing {

class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;

  // Allocations by this thread since construction (realloc counts as one).
  std::int64_t count() const { return count_; }

 private:
  friend void count_allocation() noexcept;
  std::int64_t count_ = 0;
  AllocationGuard* outer_ = nullptr;
};

}  // namespace reckon::testing
