# Benchmarks and performance-regression workloads.
add_subdirectory(perf)
add_subdirectory(mujoco)
add_subdirectory(runs)  # after mujoco/: links its peer where it exists
add_subdirectory(scaling)
add_subdirectory(probes)
