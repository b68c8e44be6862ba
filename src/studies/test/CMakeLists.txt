reckon_test(studies_test
  SOURCES model_source_test.cc hq_loop_test.cc input_sign_test.cc time_histories_test.cc study_test.cc verdict_test.cc
          sweep_json_test.cc
  DEPS reckon_studies)
# `reckon stats ... --db` (issue 13 item 6): a session written through
# SessionRecorder against the equivalent CSV, run through the reckon binary.
reckon_test(session_stats_test
  SOURCES session_stats_test.cc
  DEPS reckon_studies reckon_record)
if(TARGET session_stats_test)
  target_compile_definitions(session_stats_test PRIVATE RECKON_BIN="$<TARGET_FILE:reckon>")
  add_dependencies(session_stats_test reckon)
endif()
