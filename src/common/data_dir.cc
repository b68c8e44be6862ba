#include "common/data_dir.h"

#include <cstdlib>

#ifndef RECKON_DATA_DIR
#error "RECKON_DATA_DIR must be defined by the build"
#endif

namespace reckon {
std::filesystem::path data_dir() {
  if (const char* env = std::getenv("RECKON_DATA_DIR"); env && *env) return env;
  return RECKON_DATA_DIR;
}
}  // namespace reckon
