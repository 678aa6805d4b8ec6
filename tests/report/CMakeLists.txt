# The report library in process: metrics.csv read back, the SVG writer, runs compared.
ogmp_test(report_tests SOURCES
  metrics_csv_test.cpp
  run_comparison_test.cpp
  svg_plot_test.cpp
  learning_curves_test.cpp
  LIBS ogmp::report)
