#pragma once
// The one error path of every reckon program (issue 16 item 4): whatever was
// thrown becomes one printable line on stderr and exit 2 (input) or 3
// (numerical failure). Nothing a user can cause exits 1 or aborts.
#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <string_view>

namespace reckon {

// Longest error line printed; long values are cut inside it.
inline constexpr std::size_t kMaxErrorLineChars = 300;
// Longest echo of a user's value inside an error line.
inline constexpr std::size_t kMaxErrorValueChars = 80;

// `text` with control characters and bytes that are not printable ASCII
// written as \n, \t, \xNN, cut to `max_chars` with "..." at the cut. The
// result is one line whatever the input was (a file name with a newline, a
// binary file's bytes).
std::string printable_text(std::string_view text, std::size_t max_chars);

// Exit codes of the README's contract.
inline constexpr int kExitInput = 2;
inline constexpr int kExitNumerical = 3;

// Maps a field name of the library to what the user typed ("--delay").
using FieldToFlag = std::function<std::string(const std::string&)>;

// Prints the line for `error` as "PROGRAM: error: ..." (or "numerical
// error") and returns the exit code. InputError names its field through
// `to_flag` and has its value cut; a CLI usage error is passed as
// `usage_error` by the caller (CLI11 is the apps' library, not common's).
int report_error(std::string_view program, const std::exception_ptr& error, const FieldToFlag& to_flag = {});
int report_usage_error(std::string_view program, std::string_view message);

}  // namespace reckon
