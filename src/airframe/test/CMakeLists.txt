reckon_test(airframe_test
  SOURCES derivatives_test.cc
  DEPS reckon_airframe)
