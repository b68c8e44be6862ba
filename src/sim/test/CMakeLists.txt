reckon_test(sim_test
  SOURCES engine_test.cc blocks_test.cc
  DEPS reckon_sim)
