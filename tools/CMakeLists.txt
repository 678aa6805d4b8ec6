# The `ogmp` executable: one file per verb, joined in main.cpp.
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
  learner_settings.cpp
  run_config.cpp
  metrics_log.cpp
  eval_report.cpp
  mode_policies.cpp
  plots.cpp
  svg_plot.cpp
)
target_include_directories(ogmp PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp PRIVATE ogmp::tasks ogmp::rl ogmp::oracle ogmp::common
  CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
# ONNX export and --policy FILE.onnx, where interop/ was built (libonnx-dev, libprotobuf-dev).
if(TARGET ogmp_interop)
  target_link_libraries(ogmp PRIVATE ogmp::interop)
endif()
if(TARGET ogmp_engine)
  target_sources(ogmp PRIVATE inspect_command.cpp bench_engine_command.cpp bench_task_command.cpp
    bench_mujoco_command.cpp bench_all_command.cpp)
  target_link_libraries(ogmp PRIVATE ogmp::engine)
  target_compile_definitions(ogmp PRIVATE OGMP_HAVE_ENGINE=1)
  # The MuJoCo peer (bench/mujoco, added after tools/) exists only where libmujoco-dev does.
  target_link_libraries(ogmp PRIVATE $<TARGET_NAME_IF_EXISTS:ogmp_bench_mujoco>)
  target_compile_definitions(ogmp PRIVATE $<$<TARGET_EXISTS:ogmp_bench_mujoco>:OGMP_HAVE_MUJOCO=1>)
endif()
