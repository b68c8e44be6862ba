reckon_test(hq_test
  SOURCES bandwidth_test.cc neal_smith_test.cc ocm_test.cc
  DEPS reckon_hq)
