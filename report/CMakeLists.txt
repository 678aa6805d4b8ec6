# Reports of runs: SVG plots, metrics.csv read back, learning curves, runs side by side. Uses
# only common (and Eigen for matrices, nlohmann_json for eval.json).
add_library(ogmp_report STATIC
  svg_plot.cpp
  metrics_csv.cpp
  learning_curves.cpp
  run_plots.cpp
  run_comparison.cpp
)
add_library(ogmp::report ALIAS ogmp_report)
target_include_directories(ogmp_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_report PUBLIC ogmp::common Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
