#pragma once
// Splitting a table's rows into samples: by the values of one or more key
// columns and, optionally, into the thesis's research-pilot groups.
#include <map>
#include <string>
#include <vector>

#include "stats/table.h"

namespace reckon::stats {

// The thesis's groups of research pilots (RP): Pilot = RP 1-3 (test pilots),
// FTE = RP 4-6 (flight test engineers), RP = all six. Printed in that order:
// RP, FTE, Pilot. rp takes the group from the pilot's number (the thesis's
// numbering); role from a column `group` holding Pilot or FTE (a session
// database records each pilot's role, so any numbering works).
enum class Grouping { none, rp, role };
Grouping parse_grouping(const std::string& text);  // "", "none", "rp" or "role"
// "Pilot" for 1-3, "FTE" for 4-6; throws InputError for any other number.
std::string rp_group(double rp_number);

struct Sample {
  std::string group;                         // "all", or RP / FTE / Pilot
  std::map<std::string, std::string> key;    // key column -> value text
  std::vector<std::string> key_order;        // the key columns as given
  std::vector<double> values;
  std::size_t missing = 0;                   // empty cells left out
};

// One sample per (group, key). Keys sort numerically where both are numbers,
// otherwise by first appearance. Empty value cells are left out and counted;
// a non-numeric cell throws InputError naming row and column.
std::vector<Sample> split_samples(const Table& table, const std::string& value_column,
                                  const std::vector<std::string>& by, Grouping grouping);

// "a,b" -> {"a","b"} (empty text -> {}).
std::vector<std::string> split_list(const std::string& text, char sep = ',');

}  // namespace reckon::stats
