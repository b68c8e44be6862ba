reckon_test(plot_test SOURCES gnuplot_test.cc chart_test.cc DEPS reckon_plot)
