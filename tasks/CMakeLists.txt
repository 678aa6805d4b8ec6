# Tasks join the engine (or a simple analytic model) with an oracle into a VecEnv:
# observation layout, reward terms, terminations, reset distribution and metrics.
add_library(ogmp_tasks
  task_factory.cpp
  reach_avoid/reach_avoid_env.cpp
)
add_library(ogmp::tasks ALIAS ogmp_tasks)
target_include_directories(ogmp_tasks PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_tasks PUBLIC ogmp::rl ogmp::oracle ogmp::common TBB::tbb)

# The loco-manipulation tasks need the Bullet engine.
if(TARGET ogmp_engine)
  target_sources(ogmp_tasks PRIVATE
    loco_manipulation/loco_manipulation_settings.cpp
    loco_manipulation/loco_manipulation_env.cpp)
  target_link_libraries(ogmp_tasks PUBLIC ogmp::engine)
  target_compile_definitions(ogmp_tasks PUBLIC OGMP_HAVE_ENGINE=1)
endif()
