#pragma once
// Writing an output file (CSV, JSON, figure data, a gnuplot script) so that a
// failure is an error naming the user's field: a missing folder, a folder in
// the way, a full disk (ENOSPC shows only at flush or close) - never
// "success" over a file that holds nothing (issue 16 item 3).
#include <fstream>
#include <string>

namespace reckon {

// Opened for writing (truncated); InputError(field, path, "cannot be written: why").
std::ofstream open_output_file(const std::string& field, const std::string& path, bool binary = false);
// Flushes and closes; InputError when any byte did not reach the file.
void close_output_file(std::ofstream& out, const std::string& field, const std::string& path);
// Both, for content held in memory.
void write_output_file(const std::string& field, const std::string& path, const std::string& content);

// The folder `dir` (and its parents) exists afterwards; InputError(field,
// dir, why) when a file is in the way or it cannot be made.
void make_output_folder(const std::string& field, const std::string& dir);

// stdout flushed and checked at a program's end (a closed pipe, /dev/full);
// InputError("stdout", ...) when what was printed did not all go out.
void finish_standard_output();

}  // namespace reckon
