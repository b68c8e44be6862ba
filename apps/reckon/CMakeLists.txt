# The command line. Each command family is one file with a register_*()
# function called from main.cc; the files parse flags, call the library
# (the studies module and below) and print.
add_executable(reckon main.cc cli_common.cc model_input.cc hq_input.cc cmd_model.cc cmd_lti.cc cmd_link.cc cmd_stats.cc
  cmd_reproduce_stats.cc cmd_design.cc cmd_hq.cc cmd_reproduce_hq.cc cmd_sim.cc cmd_reproduce_link.cc cmd_record.cc
  cmd_identify.cc
  cmd_study.cc cmd_reproduce_all.cc)
target_link_libraries(reckon PRIVATE reckon_studies reckon_sim reckon_lti reckon_airframe reckon_link reckon_stats
  reckon_compensate reckon_hq reckon_record reckon_identify CLI11::CLI11 nlohmann_json::nlohmann_json)
reckon_warnings(reckon)
