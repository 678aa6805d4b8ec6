ogmp_test(rl_tests SOURCES
  gradient_check.hpp
  mlp_test.cpp
  recurrent_check.hpp
  lstm_test.cpp
  gru_test.cpp
  trajectories_test.cpp
  recurrent_ppo_test.cpp
  gaussian_test.cpp
  ppo_test.cpp
  gae_test.cpp
  evaluation_test.cpp
  mode_switched_policy_test.cpp
  prepacked_gemm_test.cpp
  normalizer_test.cpp
  checkpoint_test.cpp
  LIBS ogmp::rl)
