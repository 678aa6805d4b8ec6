# ogmp_perf: fixed, deterministic workloads whose instruction counts CI compares with
# bench/perf/baseline.json (bench/perf/check.sh). Built without -march=native by that script,
# since valgrind does not decode AVX-512 and counts must not depend on the host's vector unit.
if(TARGET ogmp_engine)
  add_executable(ogmp_perf perf_workloads.cpp)
  target_include_directories(ogmp_perf PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(ogmp_perf PRIVATE ogmp::app ogmp::engine ogmp::tasks ogmp::oracle ogmp::rl TBB::tbb)
endif()
