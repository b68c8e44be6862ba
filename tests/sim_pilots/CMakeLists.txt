# The hq -> sim pilot bridge (studies/sim_pilots.h) with both modules:
# the OCM pilot flown against hq's covariance prediction, the Neal-Smith
# pilot against hq's transfer function.
reckon_test(sim_pilots_test
  SOURCES ocm_covariance_test.cc ocm_describing_function_test.cc neal_smith_pilot_test.cc
  DEPS reckon_studies reckon_sim reckon_hq reckon_compensate)
