reckon_test(compensate_test
  SOURCES lead_lag_washout_test.cc predictor_test.cc kalman_spec_test.cc horizon_test.cc spec_factory_test.cc
  DEPS reckon_compensate reckon_airframe)
