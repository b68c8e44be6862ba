reckon_test(stats_test
  SOURCES descriptive_test.cc welch_test.cc chi_square_test.cc rsm_test.cc table_test.cc reproduce_test.cc
  DEPS reckon_stats)
