# The measuring code of the `ogmp bench` verbs, one benchmark per file: each run_*_bench returns
# the JSON its verb writes with --json, each print_*_bench its table; `ogmp bench all` runs them
# in one process; bench_table prints every table alike. Without the engine only the learner's
# benchmark builds.
add_library(ogmp_bench STATIC bench_table.cpp ppo_bench.cpp)
add_library(ogmp::bench ALIAS ogmp_bench)
# One benchmark per file, each with its own helpers (seconds_since) in an anonymous namespace:
# the sanitizer builds' CMAKE_UNITY_BUILD must not join them.
set_target_properties(ogmp_bench PROPERTIES UNITY_BUILD OFF)
target_include_directories(ogmp_bench PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_bench PUBLIC ogmp::app ogmp::tasks ogmp::rl ogmp::common nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
if(TARGET ogmp_engine)
  target_sources(ogmp_bench PRIVATE engine_bench.cpp task_bench.cpp mujoco_bench.cpp all_bench.cpp)
  target_link_libraries(ogmp_bench PUBLIC ogmp::engine)
  # The MuJoCo peer (bench/mujoco) exists only where libmujoco-dev does.
  if(TARGET ogmp_bench_mujoco)
    target_link_libraries(ogmp_bench PRIVATE ogmp::bench_mujoco)
    set_source_files_properties(mujoco_bench.cpp PROPERTIES COMPILE_DEFINITIONS OGMP_HAVE_MUJOCO=1)
  endif()
endif()
