reckon_test(airframe_test
  SOURCES derivatives_test.cc models_test.cc aircraft_toml_test.cc catalogue_test.cc literal_factor_fit_test.cc
  DEPS reckon_airframe)
