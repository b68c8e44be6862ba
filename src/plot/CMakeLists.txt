# plot: charts drawn by gnuplot. gnuplot.h runs the program without a shell
# (argv and the script on its stdin), the one place reckon starts it.
reckon_module(plot
  SOURCES gnuplot.cc chart.cc
  DEPS reckon_common)
add_subdirectory(test)
