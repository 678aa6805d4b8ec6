# The application layer behind the `ogmp` verbs: run directories and their start rules, the
# training loop and its checkpoint cadence, metrics.csv, the evaluation report, the run config
# and the learner's settings, the checkpoint sweep, the multi-policy baseline's per-mode runs,
# one played episode.
# May use tasks, rl, engine, oracle, viewer, report and common.
add_library(ogmp_app STATIC
  run_config.cpp
  earlier_defaults.cpp
  run_directory.cpp
  learner_settings.cpp
  metrics_log.cpp
  trainer.cpp
  training_progress.cpp
  play_episode.cpp
  eval_report.cpp
  eval_progress.cpp
  mode_motion.cpp
  object_bearing.cpp
  episode_end_state.cpp
  checkpoint_sweep.cpp
  eval_plots.cpp
  mode_policies.cpp
  physics_choice.cpp
)
add_library(ogmp::app ALIAS ogmp_app)
target_include_directories(ogmp_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_app PUBLIC ogmp::tasks ogmp::rl ogmp::oracle ogmp::report ogmp::common
  nlohmann_json::nlohmann_json TBB::tbb)
# `ogmp eval --physics mujoco`, where MuJoCo physics is built (libmujoco-dev).
# (One file knows it: the definition stays off the other targets' command lines.)
if(TARGET ogmp_engine_mujoco)
  target_link_libraries(ogmp_app PRIVATE ogmp::engine_mujoco)
  set_source_files_properties(physics_choice.cpp PROPERTIES COMPILE_DEFINITIONS OGMP_HAVE_MUJOCO_PHYSICS=1)
endif()
# A played episode records the 3-D scene where the replay viewer is built (zlib).
if(TARGET ogmp_viewer)
  target_link_libraries(ogmp_app PUBLIC ogmp::viewer)
  set_source_files_properties(play_episode.cpp PROPERTIES COMPILE_DEFINITIONS OGMP_HAVE_VIEWER=1)
endif()
