# The learner: networks, PPO, rollout storage, the training loop, checkpoints, policies.
# Knows only its VecEnv interface, never a concrete task.
add_library(ogmp_rl
  gemm_blocking.cpp
  linear.cpp
  mlp.cpp
  lstm.cpp
  prepacked_gemm.cpp
  gru.cpp
  memory.cpp
  trajectories.cpp
  actor_critic.cpp
  gae.cpp
  ppo.cpp
  checkpoint.cpp
  policy.cpp
  mode_switched_policy.cpp
  runner.cpp
  evaluation.cpp
)
add_library(ogmp::rl ALIAS ogmp_rl)
target_include_directories(ogmp_rl PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_rl PUBLIC Eigen3::Eigen TBB::tbb ogmp::common)
