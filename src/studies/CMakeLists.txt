# studies: the wiring between modules that may not include one another (hq,
# compensate, sim, link, stats): model loading, the loop a criterion
# analyses, the hq -> sim pilot bridge, the robustness and reproduce studies,
# time-history files and the JSON every front end prints (docs/studies.md).
reckon_module(studies
  SOURCES model_source.cc hq_loop.cc sim_pilots.cc sensitivity.cc hq_json.cc stats_json.cc sim_json.cc
          time_histories.cc reproduce_hq.cc reproduce_sim.cc reproduce_link.cc
  DEPS reckon_hq reckon_compensate reckon_sim reckon_link reckon_stats reckon_airframe reckon_lti reckon_plot
       reckon_common nlohmann_json::nlohmann_json)
add_subdirectory(test)
