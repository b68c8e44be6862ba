// merge_sweep_shards: the grid put back in index order, gaps listed, and
// shards that cannot belong together refused naming the file.
#include "studies/sweep_json.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace reckon::studies {
namespace {

using nlohmann::json;

json point(std::uint64_t index, double rmste) {
  return json{{"index", index},
              {"additional_delay_ms", 10.0 * static_cast<double>(index)},
              {"rmste_deg", {{"mean", rmste}}},
              {"rmsde_deg", {{"mean", rmste / 2}}},
              {"pio_runs", 0}};
}

json shard(int index, int count, std::vector<json> points) {
  return json{{"experiment", "e"}, {"seed", 7},      {"runs", 3},
              {"grid", {{"delays_s", {0.0, 0.01, 0.02, 0.03, 0.04}}, {"text", "0:0.04:0.01"}}},
              {"shard", {{"index", index}, {"count", count}}},
              {"points", points}};
}

TEST(MergeSweepShards, PutsThePointsBackInGridOrderWhateverTheFileOrder) {
  const json a = shard(0, 2, {point(0, 1.0), point(2, 1.2), point(4, 1.4)});
  const json b = shard(1, 2, {point(1, 1.1), point(3, 1.3)});
  const json m = merge_sweep_shards({b, a}, {"b.json", "a.json"});
  ASSERT_EQ(m["points"].size(), 5u);
  for (std::uint64_t i = 0; i < 5; ++i) {
    EXPECT_EQ(m["points"][i]["index"].get<std::uint64_t>(), i);
    EXPECT_DOUBLE_EQ(m["points"][i]["rmste_deg"]["mean"].get<double>(), 1.0 + 0.1 * static_cast<double>(i));
  }
  EXPECT_TRUE(m["complete"].get<bool>());
  EXPECT_TRUE(m["missing_points"].empty());
  EXPECT_FALSE(m.contains("shard"));
  EXPECT_EQ(m["merged_files"], json({"b.json", "a.json"}));
  EXPECT_EQ(m["seed"], 7);
}

TEST(MergeSweepShards, ListsTheGridIndicesNoShardRan) {
  const json a = shard(0, 2, {point(0, 1.0), point(2, 1.2), point(4, 1.4)});
  const json m = merge_sweep_shards({a}, {"a.json"});
  EXPECT_FALSE(m["complete"].get<bool>());
  EXPECT_EQ(m["missing_points"], json({1, 3}));
  EXPECT_EQ(m["points"].size(), 3u);
}

TEST(MergeSweepShards, RefusesAPointInTwoShards) {
  const json a = shard(0, 2, {point(0, 1.0), point(2, 1.2)});
  const json b = shard(1, 2, {point(1, 1.1), point(2, 1.2)});
  try {
    merge_sweep_shards({a, b}, {"a.json", "b.json"});
    FAIL() << "a duplicated point was merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("point 2"), std::string::npos) << e.what();
  }
}

TEST(MergeSweepShards, RefusesShardsOfAnotherRun) {
  const json a = shard(0, 2, {point(0, 1.0)});
  json b = shard(1, 2, {point(1, 1.1)});
  b["seed"] = 8;
  EXPECT_THROW(merge_sweep_shards({a, b}, {"a.json", "b.json"}), InputError);
  json c = shard(1, 2, {point(1, 1.1)});
  c["runs"] = 4;
  EXPECT_THROW(merge_sweep_shards({a, c}, {"a.json", "c.json"}), InputError);
}

TEST(MergeSweepShards, RefusesWhatIsNotASweepDocument) {
  EXPECT_THROW(merge_sweep_shards({json{{"points", json::array()}}}, {"x.json"}), InputError);
  json bad = shard(0, 1, {json{{"index", 0}}});  // a point without its numbers
  EXPECT_THROW(merge_sweep_shards({bad}, {"bad.json"}), InputError);
  EXPECT_THROW(merge_sweep_shards({}, {}), InputError);
}

}  // namespace
}  // namespace reckon::studies
