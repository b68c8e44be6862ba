// common/output_file.h: a write that did not reach its file is an error
// naming the field: a full disk (/dev/full), a missing folder, a folder in
// the way.
#include "common/output_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.h"

namespace reckon {
namespace {

TEST(OutputFile, AFullDiskIsAnError) {
  ASSERT_TRUE(std::filesystem::exists("/dev/full"));
  try {
    write_output_file("--csv", "/dev/full", std::string(1 << 16, 'x'));
    FAIL() << "a write to /dev/full succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--csv");
    EXPECT_NE(e.why().find("No space left"), std::string::npos) << e.what();
  }
}

TEST(OutputFile, MissingFolderAndFolderInTheWayAreNamed) {
  try {
    write_output_file("--out", "/nonexistent-reckon-dir/x.csv", "x");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.why().find("does not exist"), std::string::npos) << e.what();
  }
  const auto dir = std::filesystem::temp_directory_path();
  try {
    write_output_file("--out", dir.string(), "x");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.why().find("is a folder"), std::string::npos) << e.what();
  }
}

TEST(OutputFile, AFileWhereAFolderIsWantedIsNamed) {
  const auto file = std::filesystem::temp_directory_path() / "reckon_output_file_test_plain";
  write_output_file("--figures", file.string(), "x");
  try {
    make_output_folder("--figures", file.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--figures");
    EXPECT_NE(e.why().find("is a file"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace reckon
