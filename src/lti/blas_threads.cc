#include "lti/blas_threads.h"

#include <dlfcn.h>

namespace reckon::lti {

bool use_single_threaded_blas() {
  // Looked up, not linked: the reference BLAS has no such function.
  using SetThreads = void (*)(int);
  auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (!set) return false;
  set(1);
  return true;
}

}  // namespace reckon::lti
