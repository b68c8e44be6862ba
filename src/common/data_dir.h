#pragma once
#include <filesystem>

namespace reckon {
// The folder holding aircraft/ and thesis/: $RECKON_DATA_DIR if set, else the
// folder the build was configured with.
std::filesystem::path data_dir();
}  // namespace reckon
