# Rating statistics (Appendix F of the thesis): descriptive statistics with the
# thesis's 90 % CI convention, Welch t-test, chi-square, response surfaces.
reckon_module(stats
  SOURCES table.cc csv.cc sqlite_table.cc student_t.cc descriptive.cc groups.cc welch.cc
          chi_square.cc regression.cc rsm.cc selection.cc thesis_tables.cc reproduce.cc figures.cc
  DEPS reckon_common reckon_plot Eigen3::Eigen Boost::headers SQLite::SQLite3)
target_compile_definitions(reckon_stats PRIVATE RECKON_GNUPLOT="gnuplot")
add_subdirectory(test)
