#pragma once
// The JSON conventions every reckon document shares: an undefined result is
// null (never NaN or Inf), and the reason it is undefined travels beside it.
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace reckon::studies {

// An optional result as JSON: null when absent and, for a floating-point
// value, when not finite.
template <class T>
nlohmann::json opt(const std::optional<T>& v) {
  if constexpr (std::is_floating_point_v<T>) {
    if (v && !std::isfinite(*v)) return nlohmann::json(nullptr);
  }
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// A number, or null when it is not finite.
inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// {"field": "why it is undefined", ...}
inline nlohmann::json reasons_json(const std::vector<std::pair<std::string, std::string>>& reasons) {
  nlohmann::json r = nlohmann::json::object();
  for (const auto& [k, v] : reasons) r[k] = v;
  return r;
}

}  // namespace reckon::studies
