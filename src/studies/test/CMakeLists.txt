reckon_test(studies_test
  SOURCES model_source_test.cc hq_loop_test.cc time_histories_test.cc
  DEPS reckon_studies)
