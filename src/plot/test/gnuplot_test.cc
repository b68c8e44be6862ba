// The gnuplot runner: the script reaches gnuplot on stdin, relative paths
// resolve in the working folder, a shell metacharacter in a folder name is
// only a name, and a failure is reported, not hidden.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "plot/gnuplot.h"

namespace reckon::plot {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Gnuplot, ScriptOnStdinRunsInTheWorkingFolder) {
  // A folder name a shell line would split and run: here it is just a name.
  const fs::path dir = fresh_dir("reckon plot 'x'; touch pwned");
  const GnuplotRun r = run_gnuplot("set print 'sum.txt'\nprint 2+3\nunset print\nprint 7*6\n", dir);
  ASSERT_TRUE(r.ok()) << r.output;
  std::ifstream in(dir / "sum.txt");
  int v = 0;
  in >> v;
  EXPECT_EQ(v, 5);
  // `print` without `set print` goes to stderr, which comes back here.
  EXPECT_NE(r.output.find("42"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "pwned"));
  EXPECT_FALSE(fs::exists("pwned"));
  fs::remove_all(dir);
}

TEST(Gnuplot, ErrorsAndMissingProgramAreReported) {
  // gnuplot is a dependency (scripts/setup.sh installs it).
  const GnuplotRun bad = run_gnuplot("plot sin(x) with nonsense_style\n");
  EXPECT_TRUE(bad.started);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.output.find("nonsense_style"), std::string::npos) << bad.output;
  const GnuplotRun missing = run_gnuplot("print 1\n", {}, "reckon-no-such-program");
  EXPECT_FALSE(missing.started);
  EXPECT_FALSE(missing.ok());
}

}  // namespace
}  // namespace reckon::plot
