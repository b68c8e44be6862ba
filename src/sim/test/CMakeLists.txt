reckon_test(sim_test
  SOURCES engine_test.cc blocks_test.cc experiment_test.cc reproduce_test.cc remnant_test.cc link_test.cc
          observer_test.cc identification_input_test.cc
  DEPS reckon_sim)
reckon_test(sim_alloc_test
  SOURCES alloc_test.cc
  DEPS reckon_sim)
