# hq: handling-qualities prediction with time delay - Bandwidth, Neal-Smith,
# the Optimal Control Model pilot (thesis 2.4, 3.1, Appendix A).
reckon_module(hq
  SOURCES category.cc root_finding.cc factored_response.cc response_walk.cc chr_regression.cc bandwidth_levels.cc bandwidth.cc neal_smith_levels.cc neal_smith.cc ocm.cc reproduce.cc charts.cc
  DEPS reckon_lti reckon_airframe reckon_common)
add_subdirectory(test)
# The charts (charts.cc) run gnuplot through plot's runner.
target_link_libraries(reckon_hq PUBLIC reckon_plot)
