# The `ogmp` executable: one file per verb, each parsing its flags and calling app/, report/
# and bench/; joined in main.cpp.
add_executable(ogmp
  main.cpp
  train_command.cpp
  eval_command.cpp
  play_command.cpp
  export_command.cpp
  plot_command.cpp
  compare_command.cpp
  bench_command.cpp
  bench_ppo_command.cpp
)
target_include_directories(ogmp PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp PRIVATE ogmp::app ogmp::report ogmp::bench ogmp::tasks ogmp::rl ogmp::oracle ogmp::common
  CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
# ONNX export and --policy FILE.onnx, where interop/ was built (libonnx-dev, libprotobuf-dev).
if(TARGET ogmp_interop)
  target_link_libraries(ogmp PRIVATE ogmp::interop)
endif()
if(TARGET ogmp_engine)
  target_sources(ogmp PRIVATE inspect_command.cpp inspect_policy.cpp bench_engine_command.cpp bench_task_command.cpp
    bench_mujoco_command.cpp bench_all_command.cpp)
  target_link_libraries(ogmp PRIVATE ogmp::engine)
  target_compile_definitions(ogmp PRIVATE OGMP_HAVE_ENGINE=1)
endif()
# `ogmp view` and play's --html/--keyframes/--video: the replay viewer (where the engine is).
if(TARGET ogmp_viewer)
  target_sources(ogmp PRIVATE view_command.cpp replay_outputs.cpp)
  target_link_libraries(ogmp PRIVATE ogmp::viewer)
  target_compile_definitions(ogmp PRIVATE OGMP_HAVE_VIEWER=1)
endif()
