#pragma once
// One table (or view) of a station session database, read as text cells.
#include <string>

#include "stats/table.h"

namespace reckon::stats {
Table read_sqlite_table(const std::string& path, const std::string& table);
}  // namespace reckon::stats
