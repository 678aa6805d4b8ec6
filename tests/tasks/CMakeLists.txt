ogmp_test(tasks_tests SOURCES
  reach_avoid_env_test.cpp
  task_factory_test.cpp
  training_test.cpp
  LIBS ogmp::tasks)
