#pragma once
// `reckon reproduce all`'s files: DIR/reproduce.json (reproduce_all_json),
// DIR/report.html (self-contained: the figures inline as SVG, no script, no
// network) and the figures themselves, SVG and PNG, in DIR/plots: the
// Chapter 3 Bandwidth and Neal-Smith charts (hq's writers, as reproduce hq
// --plot draws them) and Figures 5.1-5.8 (stats, as reproduce stats
// --figures draws them).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/reproduce_all.h"

namespace reckon::studies {

struct ReproductionFiles {
  std::filesystem::path report, json;
  std::vector<std::filesystem::path> plots;
};

// InputError "--out" when DIR cannot be created or written (a file in the
// way, no permission); NumericalError when gnuplot fails or is missing.
ReproductionFiles write_reproduction(const std::filesystem::path& dir, const ReproduceAll& r);

// The page for the document `doc` (reproduce_all_json) with the SVG figures
// of `plots_dir` inline (exposed for tests).
std::string reproduction_html(const nlohmann::json& doc, const std::filesystem::path& plots_dir);

}  // namespace reckon::studies
