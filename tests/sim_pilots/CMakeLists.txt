# The hq -> sim pilot bridge (apps/reckon/sim_pilots.cc) with both modules:
# the OCM pilot flown against hq's covariance prediction, the Neal-Smith
# pilot against hq's transfer function.
reckon_test(sim_pilots_test
  SOURCES ocm_covariance_test.cc ocm_describing_function_test.cc neal_smith_pilot_test.cc ${PROJECT_SOURCE_DIR}/apps/reckon/sim_pilots.cc
  DEPS reckon_sim reckon_hq reckon_compensate)
target_include_directories(sim_pilots_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/reckon)
