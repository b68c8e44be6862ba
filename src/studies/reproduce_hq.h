#pragma once
// `reckon reproduce hq` as a study: the Chapter 3 predictions of hq
// (hq/reproduce.h) as one JSON document and as Bandwidth and Neal-Smith
// charts across delay.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hq/reproduce.h"

namespace reckon::studies {

// points (each criterion's result, its error against the flown rating and
// whether the Level matches) and the per-method summary.
nlohmann::json hq_reproduction_json(const hq::HqReproduction& r);

// bandwidth_cat_{A,C} and neal_smith_cat_{A,C} charts (PNG and SVG), one
// trace per configuration across its delays; returns the files written.
std::vector<std::string> write_hq_reproduction_charts(const hq::HqReproduction& r, const std::string& dir);

}  // namespace reckon::studies
