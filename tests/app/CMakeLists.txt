# The application layer in process: run directories and their rules, metrics.csv, the trainer,
# the evaluation report and the checkpoint sweep, one played episode, what stored configs mean
# by keys they lack.
ogmp_test(app_tests SOURCES
  run_directory_test.cpp
  metrics_log_test.cpp
  eval_report_test.cpp
  eval_progress_test.cpp
  mode_motion_test.cpp
  object_bearing_test.cpp
  episode_end_state_test.cpp
  trainer_test.cpp
  play_episode_test.cpp
  exact_resume_test.cpp
  learner_settings_test.cpp
  earlier_defaults_test.cpp
  checkpoint_sweep_test.cpp
  LIBS ogmp::app)
