#pragma once
// Runs gnuplot on a script. No shell is involved: the program is started
// with posix_spawnp from an argv, the script goes to its stdin through a
// pipe, and its stdout and stderr come back through another, so no path or
// title in the script can be read as a shell command.
#include <filesystem>
#include <string>

namespace reckon::plot {

struct GnuplotRun {
  bool started = false;  // false: the program was not found or could not be spawned
  int exit_code = -1;    // the program's exit status; -1 when it did not exit normally
  std::string output;    // what it wrote on stdout and stderr
  bool ok() const { return started && exit_code == 0; }
};

// Runs `program` (looked up on PATH) with `script` on its stdin. A relative
// path in the script is read from `working_dir` when one is given (the
// program is started there), else from the current directory.
GnuplotRun run_gnuplot(const std::string& script, const std::filesystem::path& working_dir = {},
                       const std::string& program = "gnuplot");

}  // namespace reckon::plot
