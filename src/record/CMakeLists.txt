# The session database (issue 13 item 6): one SQLite file per session in WAL
# mode, written from the station's real-time loop without blocking it, and
# read back for export and statistics. docs/record.md has the schema.
# libmatio (Debian's libmatio-dev) writes the .mat export.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
reckon_module(record
  SOURCES rows.cc sqlite.cc schema.cc session_recorder.cc session_reader.cc
          export.cc export_table.cc export_csv.cc export_json.cc export_mat.cc check.cc
  DEPS reckon_common SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads PkgConfig::MATIO)
add_subdirectory(test)
