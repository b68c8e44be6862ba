// common/error_line.h: one printable line whatever was thrown, and the exit
// codes of the README's contract.
#include "common/error_line.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "common/error.h"

namespace reckon {
namespace {

TEST(PrintableText, EscapesControlAndNonAsciiBytes) {
  EXPECT_EQ(printable_text("a\nb\tc\rd", 100), "a\\nb\\tc\\rd");
  EXPECT_EQ(printable_text(std::string("x\x01\x7f\xff", 4), 100), "x\\x01\\x7f\\xff");
  EXPECT_EQ(printable_text("plain text", 100), "plain text");
}

TEST(PrintableText, CutsAtTheLimitAndSaysSo) {
  const std::string cut = printable_text(std::string(500, 'x'), 50);
  EXPECT_EQ(cut.size(), 50u);
  EXPECT_EQ(cut.substr(47), "...");
  // An escape is never split: the cut falls before it.
  const std::string esc = printable_text(std::string(8, 'y') + "\n\n\n\n", 12);
  EXPECT_LE(esc.size(), 12u);
  EXPECT_EQ(esc.substr(esc.size() - 3), "...");
  EXPECT_EQ(esc.find("\\\\"), std::string::npos);
}

int code_of(const std::exception_ptr& e) {
  testing::internal::CaptureStderr();
  const int code = report_error("prog", e, [](const std::string& f) { return f == "lib.delay" ? "--delay" : f; });
  const std::string line = testing::internal::GetCapturedStderr();
  EXPECT_EQ(line.find('\n'), line.size() - 1) << line;  // exactly one line
  EXPECT_LE(line.size(), kMaxErrorLineChars + 1) << line;
  return code;
}

TEST(ReportError, MapsEveryFailureToTwoOrThree) {
  EXPECT_EQ(code_of(std::make_exception_ptr(InputError("f", "v", "why"))), kExitInput);
  EXPECT_EQ(code_of(std::make_exception_ptr(NumericalError("no convergence"))), kExitNumerical);
  EXPECT_EQ(code_of(std::make_exception_ptr(std::bad_alloc())), kExitInput);
  EXPECT_EQ(code_of(std::make_exception_ptr(std::runtime_error("raw"))), kExitInput);
  EXPECT_EQ(code_of(std::make_exception_ptr(42)), kExitInput);
}

TEST(ReportError, NamesTheFlagAndCutsTheValue) {
  testing::internal::CaptureStderr();
  report_error("prog", std::make_exception_ptr(InputError("lib.delay", std::string(1000, '7') + "\nx", "too long")),
               [](const std::string& f) { return f == "lib.delay" ? "--delay" : f; });
  const std::string line = testing::internal::GetCapturedStderr();
  EXPECT_EQ(line.rfind("prog: error: --delay = 777", 0), 0u) << line;
  EXPECT_NE(line.find("...: too long"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), line.size() - 1);
}

TEST(ReportError, NumericalErrorsSayNumerical) {
  testing::internal::CaptureStderr();
  report_error("prog", std::make_exception_ptr(NumericalError("Riccati did not converge")));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "prog: numerical error: Riccati did not converge\n");
}

}  // namespace
}  // namespace reckon
