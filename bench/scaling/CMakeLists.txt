# The plot of the scaling sweep (run_scaling.sh), with the project's own SVG writer.
add_executable(ogmp_plot_scaling plot_scaling.cpp ${CMAKE_SOURCE_DIR}/tools/svg_plot.cpp)
target_include_directories(ogmp_plot_scaling PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_plot_scaling PRIVATE Eigen3::Eigen)
