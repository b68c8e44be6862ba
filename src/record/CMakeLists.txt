# The session database (issue 13 item 6): one SQLite file per session in WAL
# mode, written from the station's real-time loop without blocking it, and
# read back for export and statistics. docs/record.md has the schema.
# libmatio (Debian's libmatio-dev) writes the .mat export. It is loaded
# with dlopen by its soname when the first .mat is written, not linked: its
# HDF5 chain is 37 shared libraries that every command paid for at start-up
# (record/matio_library.h). The soname is read from the library found here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED matio)
find_library(RECKON_MATIO_LIBRARY NAMES matio HINTS ${MATIO_LIBRARY_DIRS} REQUIRED)
get_filename_component(_matio_real "${RECKON_MATIO_LIBRARY}" REALPATH)
find_program(RECKON_READELF NAMES readelf ${CMAKE_READELF} REQUIRED)
execute_process(COMMAND ${RECKON_READELF} -d "${_matio_real}" OUTPUT_VARIABLE _matio_dynamic RESULT_VARIABLE _matio_rc)
string(REGEX MATCH "Library soname: \\[([a-zA-Z0-9._+-]+)\\]" _matio_soname_line "${_matio_dynamic}")
if(NOT _matio_rc EQUAL 0 OR NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "record: cannot read the soname of ${_matio_real}")
endif()
set(RECKON_MATIO_SONAME "${CMAKE_MATCH_1}")
reckon_module(record
  SOURCES rows.cc sqlite.cc schema.cc session_recorder.cc session_reader.cc
          export.cc export_table.cc export_csv.cc export_json.cc export_mat.cc matio_library.cc check.cc
  DEPS reckon_common SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(reckon_record PRIVATE ${MATIO_INCLUDE_DIRS})
target_compile_definitions(reckon_record PRIVATE RECKON_MATIO_SONAME="${RECKON_MATIO_SONAME}")
add_subdirectory(test)
