#pragma once
// The document of `reckon sweep` (one shard of a delay grid) and the merge of
// shard documents back into the whole grid (`reckon sweep merge`). Both live
// here, beside sim_json, so the sharded and unsharded runs are assembled and
// compared by one piece of code (the Slurm example's byte-for-byte check
// rests on it).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/experiment.h"
#include "sim/monte_carlo.h"

namespace reckon::studies {

// One shard's document: the experiment header, runs, the grid (its values
// and the text it was given as), the shard, and one point per grid index the
// shard ran (`index` is the grid index).
nlohmann::json sweep_json(const sim::Experiment& e, const std::vector<double>& grid_s, const std::string& grid_text,
                          int shard_index, int shard_count, const std::vector<sim::PointSpec>& points,
                          const std::vector<sim::PointResult>& results);

// Joins shard documents (as read from their files, named by `names` for the
// errors): refuses a document that is not a sweep's, shards of a different
// experiment, grid, seed or run count, and a point present in two shards;
// lists the grid indices no shard ran (`complete`, `missing_points`).
nlohmann::json merge_sweep_shards(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& names);

}  // namespace reckon::studies
