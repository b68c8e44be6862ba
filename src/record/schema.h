#pragma once
// The session database's schema (docs/record.md documents every column).
// Versioned twice: PRAGMA user_version holds the version the file is at, and
// the schema_version table keeps when each version was applied and by which
// station build. PRAGMA application_id marks the file as a reckon session.
#include <string>

#include "record/sqlite.h"

namespace reckon::record {

inline constexpr int kSchemaVersion = 2;
inline constexpr int kApplicationId = 0x52434B4E;  // "RCKN"

// On a new (empty) file: creates every table at kSchemaVersion. On an existing
// file: checks it is a reckon session database this build can write, and
// upgrades a version 1 file in place (one transaction).
// Throws RecordError naming the file otherwise (another application's
// database, a newer schema).
void create_or_check_schema(sql::Connection& db, const std::string& station_version);

// For a reader: checks the file is a reckon session database of a schema
// version this build reads (kSchemaVersion; a version 1 file is upgraded by
// opening it for writing).
void check_schema_readable(sql::Connection& db);

}  // namespace reckon::record
