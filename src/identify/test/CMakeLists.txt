reckon_test(identify_test
  SOURCES loes_test.cc output_error_test.cc
  DEPS reckon_identify)
