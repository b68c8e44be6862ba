#pragma once
// Reading a whole input file (CSV, JSON, TOML) with the documented size
// limit: a user pointing a flag at a disk image or /dev/zero gets an error
// naming the flag, not an exhausted machine (issue 16 item 1).
#include <cstddef>
#include <string>

namespace reckon {

inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

// The file's bytes; InputError(field, path, why) when it cannot be opened,
// is a folder, or is larger than kMaxInputFileBytes.
std::string read_input_file(const std::string& field, const std::string& path);

}  // namespace reckon
