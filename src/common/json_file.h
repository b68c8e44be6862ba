#pragma once
// Reading a JSON input (a model, a calibration, a sweep shard) with the
// project's limits, once for every module: a file too large or nested too
// deep, a number out of double's range and malformed text are InputErrors
// naming the user's field and the file, never a library's raw message or a
// stack overflow (issue 16 items 1 and 3).
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "common/input_file.h"

namespace reckon {

// Documented limits (docs/architecture.md, "Input limits"); the file size
// limit is common/input_file.h's.
inline constexpr int kMaxJsonDepth = 64;

// Parses the file at `path`; errors are InputError(field, path, why).
nlohmann::json read_json_file(const std::string& field, const std::string& path);
// Parses `text` that came from `source` (a file name, "stdin", a column).
nlohmann::json parse_json_text(const std::string& field, const std::string& source, const std::string& text);

// A nlohmann exception's reason without its "[json.exception...]" tag.
std::string json_error_reason(const nlohmann::json::exception& e);

// The path ("points[3].gain_db") of the first number in `doc` that is NaN or
// infinite, or "" when all are finite. nlohmann prints such a number as
// null, which would pass an undefined result off as a defined one.
std::string first_non_finite(const nlohmann::json& doc);

// A value as the user wrote it, cut to `max_chars` (for error lines: never a
// whole document).
std::string short_json(const nlohmann::json& j, std::size_t max_chars = 40);

}  // namespace reckon
