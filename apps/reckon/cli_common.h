#pragma once
// Shared pieces of the command line: JSON printing, list/range parsing.
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <type_traits>
#include <string>
#include <vector>

namespace reckon::cli {

// Prints one JSON document on stdout (NaN/Inf become null, never a number).
void print_json(const nlohmann::json& doc);

// An optional result as JSON: null when absent (and, for a floating-point
// value, when not finite, as print_json prints it).
template <class T>
nlohmann::json opt(const std::optional<T>& v) {
  if constexpr (std::is_floating_point_v<T>) {
    if (v && !std::isfinite(*v)) return nlohmann::json(nullptr);
  }
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// "1,2.5,3" -> {1, 2.5, 3}; throws InputError naming `field` on a bad item.
std::vector<double> parse_number_list(const std::string& field, const std::string& text);
// "START:STOP:STEP" inclusive of STOP (within STEP/1e6); throws InputError.
std::vector<double> parse_range(const std::string& field, const std::string& text);
// Prints "  NAME =" and the rows of m, for the human-readable output.
void print_matrix(const char* name, const Eigen::MatrixXd& m);

// The `reckon reproduce` parent command, created by whichever command family
// registers a reproduction first.
CLI::App* reproduce_parent(CLI::App& app);

// A finite double; throws InputError naming `field`.
double parse_number(const std::string& field, const std::string& text);

}  // namespace reckon::cli
