#include "studies/sweep_json.h"

#include <map>

#include "common/error.h"
#include "common/json_file.h"
#include "studies/sim_json.h"

namespace reckon::studies {

using nlohmann::json;

json sweep_json(const sim::Experiment& e, const std::vector<double>& grid_s, const std::string& grid_text,
                int shard_index, int shard_count, const std::vector<sim::PointSpec>& points,
                const std::vector<sim::PointResult>& results) {
  RECKON_DEMAND(points.size() == results.size(), "one result per point of the shard");
  json doc = experiment_header(e);
  doc["runs"] = e.runs;
  doc["grid"] = json{{"delays_s", grid_s}, {"text", grid_text}};
  doc["shard"] = json{{"index", shard_index}, {"count", shard_count}};
  json out = json::array();
  for (std::size_t k = 0; k < results.size(); ++k) {
    json p = point_json(results[k], points[k].config);
    p["index"] = points[k].point_id;
    // A pilot chosen by an analysis is chosen again at every delay.
    if (e.pilot_request.kind != sim::PilotRequestKind::none) p["pilot"] = pilot_json(points[k].config);
    out.push_back(p);
  }
  doc["points"] = out;
  return doc;
}

json merge_sweep_shards(const std::vector<json>& docs, const std::vector<std::string>& names) {
  RECKON_DEMAND(docs.size() == names.size(), "one name per shard document");
  if (docs.empty()) throw InputError("FILES", "(none)", "give the shard outputs (sweep --json) to merge");
  json out;
  std::map<std::uint64_t, json> points;
  std::size_t grid_size = 0;
  for (std::size_t k = 0; k < docs.size(); ++k) {
    const json& j = docs[k];
    const std::string& f = names[k];
    if (!j.is_object() || !j.contains("points") || !j.contains("grid") || !j.contains("shard"))
      throw InputError(f, "keys", "is not a `reckon sweep --json` output");
    json head = j;
    head.erase("points");
    head.erase("shard");
    try {
      if (out.is_null()) {
        out = head;
        grid_size = j.at("grid").at("delays_s").size();
      } else if (head != out) {
        throw InputError(f, "header", "comes from a different experiment, grid, seed or run count");
      }
      for (const auto& p : j.at("points")) {
        const auto idx = p.at("index").get<std::uint64_t>();
        // The keys the text table reads, checked here so a malformed shard
        // is named instead of failing later.
        (void)p.at("additional_delay_ms").get<double>();
        (void)p.at("rmste_deg").at("mean").get<double>();
        (void)p.at("rmsde_deg").at("mean").get<double>();
        (void)p.at("pio_runs").get<int>();
        if (points.count(idx)) throw InputError(f, "point " + std::to_string(idx), "appears in two shards");
        points[idx] = p;
      }
    } catch (const json::exception& e) {
      throw InputError("FILES", f, "is not a `reckon sweep --json` output (" + json_error_reason(e) + ")");
    }
  }
  json arr = json::array();
  std::vector<std::uint64_t> missing;
  for (std::uint64_t i = 0; i < grid_size; ++i) {
    if (points.count(i)) arr.push_back(points[i]);
    else missing.push_back(i);
  }
  out["points"] = arr;
  out["merged_files"] = names;
  out["complete"] = missing.empty();
  out["missing_points"] = missing;
  return out;
}

}  // namespace reckon::studies
