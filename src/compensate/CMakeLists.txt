# compensate: delay compensators (thesis Sections 2.5, 3.2-3.3, 4.2, 5.5):
# lead/lag, McFarland velocity predictor, state predictors (full state,
# Luenberger, Kalman with turbulence states), washout, display law, deadband
# model, tf:/ss: blocks in series, and the typed compensator spec with its
# text grammar and factory. Each design has a linear face
# (pilot_view) and a discrete step.
reckon_module(compensate
  SOURCES lead_lag.cc washout.cc display_law.cc input_model.cc horizon_gains.cc state_predictor.cc
          observer_predictor.cc turbulence.cc kalman_predictor.cc velocity_predictor.cc station_state.cc
          series_block.cc compensator_spec.cc spec_grammar.cc discrete_stages.cc factory.cc spec.cc sensitivity.cc
  DEPS reckon_lti reckon_airframe reckon_common)
add_subdirectory(test)
add_executable(compensate_bench bench_step.cc)
target_link_libraries(compensate_bench PRIVATE reckon_compensate)
reckon_warnings(compensate_bench)
