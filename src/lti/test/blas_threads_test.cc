// use_single_threaded_blas: with OpenBLAS in the process (Debian's default
// BLAS once octave is installed) it must leave OpenBLAS at one thread; with
// another BLAS it must report that it did nothing.
#include "lti/blas_threads.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

namespace {

TEST(BlasThreads, OpenBlasIsLeftAtOneThread) {
  const bool set = reckon::lti::use_single_threaded_blas();
  using GetThreads = int (*)();
  auto* get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  // Whatever the BLAS, the report must say whether OpenBLAS is there.
  EXPECT_EQ(set, get != nullptr);
  if (get) {
    EXPECT_EQ(get(), 1);
  }
}

}  // namespace
