# identify: aircraft derivatives from flight data (output error) and
# lower-order equivalent systems with equivalent delay (issue 18).
# Least squares through Ceres Solver (Debian libceres-dev).
reckon_module(identify
  SOURCES mismatch.cc loes.cc loes_levels.cc flight_data.cc model_response.cc output_error.cc flight_test.cc identified_aircraft.cc
          session_flight_data.cc flight_data_source.cc fit_figures.cc
  DEPS reckon_lti reckon_airframe reckon_sim reckon_record reckon_plot reckon_common Ceres::ceres tomlplusplus::tomlplusplus)
add_subdirectory(test)
