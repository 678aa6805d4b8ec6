# The plot of the scaling sweep (run_scaling.sh), with the project's own SVG writer.
add_executable(ogmp_plot_scaling plot_scaling.cpp)
target_link_libraries(ogmp_plot_scaling PRIVATE ogmp::report)
