#pragma once
// JSON for the stats commands: an undefined statistic is null, never NaN, and
// the reason travels beside it.
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "stats/descriptive.h"
#include "stats/groups.h"
#include "stats/regression.h"

namespace reckon::cli {

inline nlohmann::json opt(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
inline nlohmann::json opt(const std::optional<bool>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

// A key cell: a number where the text is one ("33" -> 33), else the text.
nlohmann::json key_value(const std::string& text);
nlohmann::json key_json(const stats::Sample& s);
nlohmann::json fit_json(const stats::LinearFit& f, double alpha);

}  // namespace reckon::cli
