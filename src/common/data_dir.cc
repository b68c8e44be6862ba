#include "common/data_dir.h"

#include <cstdlib>

#ifndef RECKON_DATA_DIR
#error "RECKON_DATA_DIR must be defined by the build"
#endif

// Defined in programs built against the installed package (reckonConfig.cmake
// compiles cmake/installed_data_dir.cc into them): the installed data
// folder. Weak and absent in this build's own binaries, whose folder is
// RECKON_DATA_DIR. A static library cannot know where it was installed.
extern "C" const char* reckon_installed_data_dir() __attribute__((weak));

namespace reckon {
std::filesystem::path data_dir() {
  if (const char* env = std::getenv("RECKON_DATA_DIR"); env && *env) return env;
  if (reckon_installed_data_dir) return reckon_installed_data_dir();
  return RECKON_DATA_DIR;
}
}  // namespace reckon
