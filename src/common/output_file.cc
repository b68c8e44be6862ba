#include "common/output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "common/error.h"

namespace reckon {

namespace {
std::string why_not_writable(const std::string& path, int err) {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (p.has_parent_path() && !std::filesystem::is_directory(p.parent_path(), ec))
    return "the folder " + p.parent_path().string() + " does not exist";
  if (std::filesystem::is_directory(p, ec)) return "is a folder";
  return err ? std::strerror(err) : "write failed";
}
}  // namespace

std::ofstream open_output_file(const std::string& field, const std::string& path, bool binary) {
  if (path.empty()) throw InputError(field, "''", "an output file name must not be empty");
  errno = 0;
  std::ofstream out(path, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!out) throw InputError(field, path, "cannot be written: " + why_not_writable(path, errno));
  return out;
}

void close_output_file(std::ofstream& out, const std::string& field, const std::string& path) {
  // A write that failed while the content was streamed left its errno
  // (ENOSPC); otherwise the flush below sets it.
  const bool failed_before = !out;
  if (!failed_before) errno = 0;
  out.flush();
  const bool flushed = static_cast<bool>(out);
  const int err = errno;
  out.close();
  if (!flushed || !out) throw InputError(field, path, std::string("cannot be written: ") + (err ? std::strerror(err) : "write failed"));
}

void write_output_file(const std::string& field, const std::string& path, const std::string& content) {
  std::ofstream out = open_output_file(field, path);
  out << content;
  close_output_file(out, field, path);
}

void make_output_folder(const std::string& field, const std::string& dir) {
  if (dir.empty()) throw InputError(field, "''", "an output folder name must not be empty");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    std::error_code ec2;
    const std::string why = std::filesystem::exists(dir, ec2) && !std::filesystem::is_directory(dir, ec2)
                                ? "is a file, not a folder"
                                : "cannot be made: " + (ec ? ec.message() : std::string("not a folder"));
    throw InputError(field, dir, why);
  }
}

void finish_standard_output() {
  errno = 0;
  std::cout.flush();
  const bool stream_ok = static_cast<bool>(std::cout);
  const bool c_ok = std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (!stream_ok || !c_ok) {
    const int err = errno;
    std::cout.clear();
    throw InputError("stdout", "(output)", std::string("cannot be written: ") + (err ? std::strerror(err) : "write failed"));
  }
}

}  // namespace reckon
