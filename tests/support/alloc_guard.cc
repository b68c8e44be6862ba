// Replaces the C allocator and operator new in the test executable and
// forwards to glibc's own entry points (__libc_malloc etc., exported by
// glibc 2.36), counting each call made while the calling thread has an
// AllocationGuard. Executable symbols interpose on every shared library,
// so allocations inside libstdc++, LAPACK or Eigen's inline code are seen.
#include "alloc_guard.h"

#include <cerrno>
#include <cstddef>
#include <malloc.h>

#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t n, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* p) noexcept;
}

namespace reckon::testing {
namespace {
// Constant-initialised and trivially destructible: reading it from inside
// malloc needs no allocation (static TLS in an executable).
thread_local AllocationGuard* t_guard = nullptr;
}  // namespace

void count_allocation() noexcept {
  if (AllocationGuard* g = t_guard) ++g->count_;
}

AllocationGuard::AllocationGuard() : outer_(t_guard) { t_guard = this; }

AllocationGuard::~AllocationGuard() {
  t_guard = outer_;
  if (outer_) outer_->count_ += count_;
}

}  // namespace reckon::testing

namespace {
using reckon::testing::count_allocation;

void* aligned(std::size_t alignment, std::size_t size) noexcept {
  count_allocation();
  return __libc_memalign(alignment, size);
}

void* new_or_throw(std::size_t size) {
  count_allocation();
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

void* aligned_new_or_throw(std::size_t size, std::align_val_t al) {
  if (void* p = aligned(static_cast<std::size_t>(al), size ? size : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count_allocation();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept { __libc_free(p); }
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept { return aligned(alignment, size); }
void* memalign(std::size_t alignment, std::size_t size) noexcept { return aligned(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = aligned(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}

// operator new would reach the counted malloc through libstdc++ anyway;
// defining it here counts it once and does not depend on how libstdc++'s
// own operator new is built.
void* operator new(std::size_t size) { return new_or_throw(size); }
void* operator new[](std::size_t size) { return new_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  count_allocation();
  return __libc_malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  count_allocation();
  return __libc_malloc(size ? size : 1);
}
void* operator new(std::size_t size, std::align_val_t al) { return aligned_new_or_throw(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return aligned_new_or_throw(size, al); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
