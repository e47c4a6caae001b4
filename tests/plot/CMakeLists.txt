# vca_plot: charts at known pixels (lines, dashes, markers, legend, ranges, panels, text).
vca_add_gtest(test_plot SOURCES test_chart.cpp DEPS vca::plot)
