#pragma once
// Response-surface regression as in Appendix F.4.1.2: least squares on coded
// factors (each factor mapped onto [-1, 1]), main effects plus chosen
// interactions, term significance, and best-model selection at the thesis's
// 90 % level, keeping the model hierarchical (an interaction only with its
// main effects). Blocks (the thesis "blocked on the type of RP" in Table
// F.20) are always in the model and never selected.
#include <optional>
#include <string>
#include <vector>

#include "stats/regression.h"
#include "stats/table.h"

namespace reckon::stats {

// A factor is a column. Numeric columns are coded (x - centre) / half-range,
// so the two levels +/-20 % become -1 and +1 and 67/100/133 ms become -1/0/1.
// Text columns have ordered levels spaced evenly on [-1, 1] (Pilot/FTE ->
// -1/+1, 1A/2A/2B -> -1/0/+1); without an explicit order they sort.
struct FactorSpec {
  std::string column;
  std::vector<std::string> levels;  // optional order for a text factor
};
// "column" or "column:L1/L2/L3".
FactorSpec parse_factor(const std::string& text);

struct FactorCoding {
  std::string column;
  bool numeric = true;
  double centre = 0, half_range = 1;   // numeric
  std::vector<std::string> levels;     // text: levels[i] -> -1 + 2 i / (k - 1)
  double code(const std::string& cell, const Table& t, std::size_t row) const;
};

enum class Selection {
  forward,   // add the most significant eligible term while p < alpha (reproduces F.3-F.10)
  backward,  // drop the least significant removable term while p > alpha
  none,      // the full model only
};
Selection parse_selection(const std::string& text);
const char* to_string(Selection s);

struct RsmOptions {
  std::vector<FactorSpec> factors;
  std::vector<std::vector<std::string>> interactions;  // each a list of factor columns
  std::vector<FactorSpec> blocks;                      // always in the model
  double alpha = 0.10;
  Selection selection = Selection::forward;
  bool select = true;  // false: same as Selection::none
};

struct RsmStep {
  std::string action;  // "added" or "removed"
  std::string term;
  std::optional<double> p_value;
};

struct RsmResult {
  std::string response;
  std::vector<FactorCoding> codings;
  std::vector<std::string> blocks;      // block terms (in every model)
  std::vector<std::string> aliased;     // terms left out because the design cannot separate them
  Selection selection = Selection::forward;
  LinearFit full;                        // every requested (non-aliased) term
  LinearFit best;                        // after selection
  std::vector<RsmStep> steps;
  std::string note;
};

RsmResult fit_response_surface(const Table& table, const std::string& response, const RsmOptions& options);

// Parses "a*b,a*c" into {{a,b},{a,c}}.
std::vector<std::vector<std::string>> parse_interactions(const std::string& text);

}  // namespace reckon::stats
