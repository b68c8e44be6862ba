// common/json_file.h: the limits of a JSON input and the non-finite check of
// a result.
#include "common/json_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace reckon {
namespace {

std::string why_of(const std::string& text) {
  try {
    parse_json_text("--model", "m.json", text);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--model");
    EXPECT_EQ(e.value(), "m.json");
    return e.why();
  }
  return "(accepted)";
}

TEST(JsonFile, RefusesNestingDeeperThanTheLimitWithoutRecursing) {
  // 100,000 levels: parsed iteratively and stopped at the limit; the old
  // path crashed dumping this value into an error message.
  const std::string deep = "{\"A\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_NE(why_of(deep).find("nested deeper than 64"), std::string::npos);
  // Exactly at the limit it is accepted.
  std::string ok;
  for (int i = 0; i < kMaxJsonDepth; ++i) ok += "[";
  for (int i = 0; i < kMaxJsonDepth; ++i) ok += "]";
  EXPECT_EQ(why_of(ok), "(accepted)");
  EXPECT_NE(why_of("[" + ok + "]").find("nested deeper"), std::string::npos);
}

TEST(JsonFile, NumbersOutOfRangeAndMalformedTextAreNamed) {
  EXPECT_NE(why_of("{\"A\": [[1e999]]}").find("outside the range of a double"), std::string::npos);
  EXPECT_EQ(why_of("{\"A\": [[1e308]]}"), "(accepted)");
  EXPECT_NE(why_of("{\"A\": ").find("malformed JSON at byte"), std::string::npos);
}

TEST(JsonFile, FilesTooLargeOrFoldersAreRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "reckon_json_file_test";
  std::filesystem::create_directories(dir);
  try {
    read_json_file("--model", dir.string());
    FAIL() << "a folder was read";
  } catch (const InputError& e) {
    EXPECT_NE(e.why().find("folder"), std::string::npos) << e.what();
  }
  const auto big = dir / "big.json";
  {
    std::ofstream f(big);
    f << "[";
    f << std::string(kMaxInputFileBytes, ' ');
    f << "]";
  }
  try {
    read_json_file("--model", big.string());
    FAIL() << "a file over the limit was read";
  } catch (const InputError& e) {
    EXPECT_NE(e.why().find("64 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(JsonFile, FirstNonFiniteNamesThePath) {
  nlohmann::json doc = {{"name", "x"}, {"points", {{{"w", 1.0}}, {{"w", std::nan("")}}}}, {"ok", nullptr}};
  EXPECT_EQ(first_non_finite(doc), "points[1].w");
  doc["points"][1]["w"] = 2.0;
  EXPECT_EQ(first_non_finite(doc), "");
  EXPECT_EQ(first_non_finite(nlohmann::json(-INFINITY)), "(the result)");
}

TEST(JsonFile, ShortJsonIsCut) {
  const nlohmann::json big = std::vector<int>(1000, 7);
  EXPECT_EQ(short_json(big).size(), 40u);
  EXPECT_EQ(short_json(nlohmann::json(3)), "3");
}

}  // namespace
}  // namespace reckon
