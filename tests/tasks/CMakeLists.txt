set(tasks_test_sources
  reach_avoid_env_test.cpp
  task_factory_test.cpp
  training_test.cpp
  onednn_training_test.cpp
  reward_terms_test.cpp
  step_driver_test.cpp
  term_table_test.cpp
  rank_share_test.cpp)
if(TARGET ogmp_engine)
  list(APPEND tasks_test_sources loco_manipulation_env_test.cpp)
endif()
ogmp_test(tasks_tests SOURCES ${tasks_test_sources} LIBS ogmp::tasks)
