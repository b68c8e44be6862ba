#pragma once
#include <filesystem>

namespace reckon {
// The folder holding aircraft/, tasks/ and thesis/: $RECKON_DATA_DIR if set;
// else, in a program built against the installed package, the installed
// <prefix>/share/reckon/data; else the folder the build was configured with.
std::filesystem::path data_dir();
}  // namespace reckon
