#pragma once
// Which rows an Appendix F analysis reads and which samples it compares:
// rows left out by a COLUMN=VALUE list, empty cells counted as a number
// (Table F.8's X after PIOR 5), and the two sides of a ttest / chi-square
// paired level by level (the thesis compares Pilot with FTE, or two
// configurations, at each delay).
#include <string>
#include <vector>

#include "stats/groups.h"
#include "stats/table.h"

namespace reckon::stats {

// Leaves out the rows whose COLUMN holds one of the values of
// "COLUMN=VALUE[,VALUE...]"; `field` names the option in errors.
Table without_rows(Table table, const std::string& spec, const std::string& field = "exclude");
// Every empty (or blank) cell of `column` becomes `value`.
void fill_empty_cells(Table& table, const std::string& column, double value);
// The rows whose `column` equals `value` (as text).
Table rows_where(const Table& table, const std::string& column, const std::string& value);

struct SamplePair {
  Sample a, b;
};
struct Comparison {
  std::string label_a, label_b;
  std::vector<SamplePair> levels;  // the levels of `by` present on both sides, in A's order
};

// Pairs the samples of the two sides level by level: the same value in
// every `by` column (numerically where both are numbers: 33 = 33.0).
// Throws InputError("by") when no level has values on both sides.
Comparison pair_levels(std::vector<Sample> a, std::vector<Sample> b, const std::vector<std::string>& by,
                       std::string label_a, std::string label_b, const std::string& by_text);

// A against B within one table: "rp" (Pilot = RP 1-3 against FTE = RP 4-6)
// or "COLUMN=A,B" (`field` names the option in errors).
Comparison compare_within(const Table& table, const std::string& value_column, const std::vector<std::string>& by,
                          const std::string& spec, const std::string& by_text, const std::string& field = "compare");

}  // namespace reckon::stats
