reckon_test(identify_test
  SOURCES loes_test.cc output_error_test.cc model_response_test.cc session_flight_data_test.cc
  DEPS reckon_identify)
