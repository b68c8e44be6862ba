// The allocation guard itself: it must see every way a step could allocate
// (operator new, malloc inside Eigen and inside the C library), exactly once
// each, on the guarded thread only.
#include "support/alloc_guard.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

using reckon::testing::AllocationGuard;

namespace {
// Keeps the compiler from removing an allocation whose result it can see is
// unused (GCC deletes unused malloc/free and new/delete pairs).
void escape(const void* p) { __asm__ volatile("" : : "g"(p) : "memory"); }
}  // namespace

TEST(AllocationGuard, SeesAnEigenDynamicTemporary) {
  // MatrixXd allocates through std::malloc (Eigen's aligned_malloc), never
  // operator new: the case a counting operator new misses.
  const Eigen::MatrixXd a = Eigen::MatrixXd::Constant(4, 4, 0.5);
  AllocationGuard guard;
  const Eigen::MatrixXd t = a * a;
  escape(t.data());
  const auto n = guard.count();
  EXPECT_DOUBLE_EQ(t.sum(), 16.0);  // 16 entries of 4 * 0.25
  EXPECT_GE(n, 1);
}

TEST(AllocationGuard, FixedSizeEigenIsNotCounted) {
  const Eigen::Matrix4d a = Eigen::Matrix4d::Constant(0.5);
  AllocationGuard guard;
  const Eigen::Matrix4d t = a * a;
  const auto n = guard.count();
  EXPECT_DOUBLE_EQ(t.sum(), 16.0);
  EXPECT_EQ(n, 0);
}

TEST(AllocationGuard, CountsOperatorNewAndMallocOnceEach) {
  AllocationGuard guard;
  auto p = std::make_unique<double>(2.5);
  void* m = std::malloc(64);
  void* c = std::calloc(8, 8);
  escape(p.get());
  escape(m);
  escape(c);
  const auto n = guard.count();
  std::free(m);
  std::free(c);
  EXPECT_EQ(*p, 2.5);
  EXPECT_EQ(n, 3);
}

TEST(AllocationGuard, SeesAllocationsInsideTheCLibrary) {
  // strdup allocates inside glibc: the replacement malloc interposes there too.
  const char* text = "theta_D";
  AllocationGuard guard;
  char* copy = strdup(text);
  const auto n = guard.count();
  ASSERT_NE(copy, nullptr);
  EXPECT_STREQ(copy, text);
  std::free(copy);
  EXPECT_EQ(n, 1);
}

TEST(AllocationGuard, CountsOnlyTheGuardedThread) {
  std::atomic<int> stage{0};
  std::int64_t worker_count = -1;
  std::thread worker([&] {
    while (stage.load() != 1) std::this_thread::yield();
    AllocationGuard own;
    std::vector<double> v(100, 1.0);
    escape(v.data());
    worker_count = own.count();
    stage.store(2);
  });
  AllocationGuard guard;
  stage.store(1);
  while (stage.load() != 2) std::this_thread::yield();
  const auto n = guard.count();
  worker.join();
  EXPECT_EQ(n, 0) << "the worker's allocation was counted on the main thread";
  EXPECT_EQ(worker_count, 1);
}

TEST(AllocationGuard, NestedGuardsAddUp) {
  AllocationGuard outer;
  std::vector<int> a(10);
  escape(a.data());
  std::int64_t inner_n = 0;
  {
    AllocationGuard inner;
    std::vector<int> b(10), c(10);
    escape(b.data());
    escape(c.data());
    inner_n = inner.count();
  }
  const auto outer_n = outer.count();
  EXPECT_EQ(inner_n, 2);
  EXPECT_EQ(outer_n, 3);
}
