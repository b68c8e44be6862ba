#pragma once
// RFC 4180 CSV (quoted fields may hold commas, quotes and newlines).
#include <string>

#include "stats/table.h"

namespace reckon::stats {
Table read_csv(const std::string& path);
Table parse_csv(const std::string& text, const std::string& source);
}  // namespace reckon::stats
