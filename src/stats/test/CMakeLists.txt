reckon_test(stats_test
  SOURCES descriptive_test.cc welch_test.cc chi_square_test.cc rsm_test.cc table_test.cc reproduce_test.cc
          thesis_conclusions_test.cc selection_test.cc
  DEPS reckon_stats)
if(RECKON_BUILD_TESTS)
  add_test(NAME stats_cli COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_stats_test.py $<TARGET_FILE:reckon>
           ${PROJECT_SOURCE_DIR}/data/thesis)
endif()
