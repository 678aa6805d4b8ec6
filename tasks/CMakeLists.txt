# Tasks join the engine (or a simple analytic model) with an oracle into a VecEnv:
# observation layout, reward terms, terminations, reset distribution and metrics.
add_library(ogmp_tasks
  task_factory.cpp
  reach_avoid/reach_avoid_env.cpp
)
add_library(ogmp::tasks ALIAS ogmp_tasks)
target_include_directories(ogmp_tasks PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_tasks PUBLIC ogmp::rl ogmp::oracle ogmp::common TBB::tbb)
