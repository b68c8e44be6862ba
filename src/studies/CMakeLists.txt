# studies: the wiring between modules that may not include one another (hq,
# compensate, sim, link, stats, record): model loading, the loop a criterion
# analyses, the hq -> sim pilot bridge, the robustness and reproduce studies,
# time-history files, a session database read as a rating table, and the
# JSON every front end prints (docs/studies.md).
reckon_module(studies
  SOURCES model_source.cc hq_loop.cc sim_pilots.cc sensitivity.cc hq_json.cc stats_json.cc sim_json.cc
          time_histories.cc reproduce_hq.cc reproduce_sim.cc reproduce_link.cc session_table.cc session_json.cc
          sensitivity_json.cc link_json.cc sweep_json.cc study.cc study_json.cc study_report.cc figures.cc html_page.cc
          verdict.cc reproduce_all.cc reproduce_report.cc
  DEPS reckon_hq reckon_compensate reckon_sim reckon_link reckon_stats reckon_record reckon_airframe reckon_lti reckon_plot
       reckon_common nlohmann_json::nlohmann_json)
add_subdirectory(test)
