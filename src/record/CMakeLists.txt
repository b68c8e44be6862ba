# The session database (issue 13 item 6): one SQLite file per session in WAL
# mode, written from the station's real-time loop without blocking it, and
# read back for export and statistics. docs/record.md has the schema.
reckon_module(record
  SOURCES rows.cc sqlite.cc schema.cc session_recorder.cc session_reader.cc
  DEPS reckon_common SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads)
add_subdirectory(test)
