# Benchmarks and performance-regression workloads.
add_subdirectory(perf)
add_subdirectory(mujoco)
add_subdirectory(scaling)
