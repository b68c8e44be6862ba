# identify: aircraft derivatives from flight data (output error) and
# lower-order equivalent systems with equivalent delay (issue 18).
# Least squares through Ceres Solver (Debian libceres-dev).
reckon_module(identify
  SOURCES mismatch.cc loes.cc loes_levels.cc
  DEPS reckon_lti reckon_airframe reckon_common Ceres::ceres)
add_subdirectory(test)
