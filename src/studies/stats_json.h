#pragma once
// JSON for the stats commands and reproduce stats: an undefined statistic is null, never NaN, and
// the reason travels beside it.
#include <cmath>
#include <filesystem>
#include <vector>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "studies/json.h"
#include "stats/descriptive.h"
#include "stats/figures.h"
#include "stats/groups.h"
#include "stats/regression.h"
#include "stats/reproduce.h"

namespace reckon::studies {

// A key cell: a number where the text is one ("33" -> 33), else the text.
nlohmann::json key_value(const std::string& text);
nlohmann::json key_json(const stats::Sample& s);
nlohmann::json fit_json(const stats::LinearFit& f, double alpha);
// reckon reproduce stats' document: each descriptive table's values and each
// model's terms, published against ours, the figures written and the counts.
nlohmann::json stats_reproduction_json(const stats::StatsReproduction& r, const std::filesystem::path& dir,
                                       const std::vector<stats::FigureFile>& figures);

}  // namespace reckon::studies
