#include "common/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace reckon {

std::string read_input_file(const std::string& field, const std::string& path) {
  const std::string too_large = "is larger than the " + std::to_string(kMaxInputFileBytes >> 20) + " MiB limit for input files";
  if (path.empty()) throw InputError(field, "''", "a file name must not be empty");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(field, path, "is a folder, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(field, path, std::string("cannot open file: ") + (errno ? std::strerror(errno) : "unreadable"));
  if (std::filesystem::is_regular_file(path, ec)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxInputFileBytes) throw InputError(field, path, too_large);
  }
  // Read in blocks and stop at the limit: a pipe or a device has no size.
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes) throw InputError(field, path, too_large);
  }
  if (in.bad()) throw InputError(field, path, "cannot be read");
  return text;
}

}  // namespace reckon
