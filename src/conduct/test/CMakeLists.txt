reckon_test(conduct_test
  SOURCES session_file_test.cc schedule_test.cc buildup_test.cc progress_test.cc model_rating_test.cc
          identification_point_test.cc
  DEPS reckon_conduct)
if(TARGET conduct_test)
  target_compile_definitions(conduct_test PRIVATE RECKON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/sessions"
                                                  RECKON_THESIS_DATA_DIR="${PROJECT_SOURCE_DIR}/data/thesis")
endif()
