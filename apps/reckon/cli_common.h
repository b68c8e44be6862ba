#pragma once
// Shared pieces of the command line: JSON printing, range parsing, the
// library-field -> flag table for error lines.
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/limits.h"
#include "common/number.h"
#include "common/option_checks.h"
#include "studies/json.h"

namespace reckon::cli {

// Prints one JSON document on stdout; NumericalError naming the first NaN or
// infinity in it instead (require_finite).
void print_json(const nlohmann::json& doc);
// NumericalError("PATH is not a finite number") for the first NaN or
// infinity in doc; text output printed from a document calls it first.
void require_finite(const nlohmann::json& doc);

// Numbers from flags: common/number.h (reckon::parse_number,
// reckon::parse_number_list), the one parser; JSON conventions:
// studies/json.h.
using studies::opt;

// "START:STOP:STEP" inclusive of STOP (within STEP/1e6); throws InputError.
std::vector<double> parse_range(const std::string& field, const std::string& text);
// "--shard I/N" (0 <= I < N integers), as sweep and study take it; InputError "--shard".
std::pair<int, int> parse_shard(const std::string& text);
// Prints "  NAME =" and the rows of m, for the human-readable output.
void print_matrix(const char* name, const Eigen::MatrixXd& m);

// The `reckon reproduce` parent command, created by whichever command family
// registers a reproduction first.
CLI::App* reproduce_parent(CLI::App& app);

// The flag a library field stands for on this command line (a small table,
// apps/reckon/cli_common.cc): "sensitivity.delay_s" -> "--delay"; the field
// itself when the CLI shows it as it is ("compensator.delay").
std::string flag_for_field(const std::string& field);

// The documented range of each numeric flag (common/limits.h), by name: a
// name means the same quantity in every reckon command.
reckon::OptionRanges option_ranges();

}  // namespace reckon::cli
