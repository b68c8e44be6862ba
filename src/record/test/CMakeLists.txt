reckon_test(record_test
  SOURCES rows_test.cc recorder_test.cc errors_test.cc crash_test.cc
  DEPS reckon_record)
# The program the crash test kills with SIGKILL.
if(RECKON_BUILD_TESTS)
  add_executable(record_crash_child crash_child.cc)
  target_link_libraries(record_crash_child PRIVATE reckon_record)
  reckon_warnings(record_crash_child)
  add_dependencies(record_test record_crash_child)
  target_compile_definitions(record_test PRIVATE RECKON_CRASH_CHILD="$<TARGET_FILE:record_crash_child>")
endif()
reckon_test(record_schema_upgrade_test
  SOURCES schema_upgrade_test.cc
  DEPS reckon_record)
if(RECKON_BUILD_TESTS)
  target_compile_definitions(record_schema_upgrade_test PRIVATE
    RECKON_SCHEMA_V1_SQL="${CMAKE_CURRENT_SOURCE_DIR}/schema_v1.sql")
endif()
reckon_test(record_export_test
  SOURCES export_test.cc
  DEPS reckon_record)
reckon_test(record_alloc_test
  SOURCES alloc_test.cc
  DEPS reckon_record)
# A small session written as a station writes one, for the command-line
# tests of `reckon record` and `reckon stats --db` (tests/cli/record_contracts.py).
if(RECKON_BUILD_TESTS)
  add_executable(record_session_fixture session_fixture.cc)
  target_link_libraries(record_session_fixture PRIVATE reckon_record)
  reckon_warnings(record_session_fixture)
endif()
