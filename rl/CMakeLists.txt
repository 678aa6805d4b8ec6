# The learner: networks, PPO, rollout storage, the training loop, checkpoints, policies.
# Knows only its VecEnv interface, never a concrete task.
add_library(ogmp_rl
  gemm_blocking.cpp
  linear.cpp
  mlp.cpp
  lstm.cpp
  lstm_cell.cpp
  prepacked_gemm.cpp
  gru.cpp
  memory.cpp
  trajectories.cpp
  actor_critic.cpp
  gae.cpp
  ppo.cpp
  checkpoint.cpp
  policy.cpp
  checkpoint_files.cpp
  mode_switched_policy.cpp
  episode_statistics.cpp
  runner.cpp
  evaluation.cpp
  sampled_action_controller.cpp
  learner_products.cpp
  bf16_rounding.cpp
)
add_library(ogmp::rl ALIAS ogmp_rl)
target_include_directories(ogmp_rl PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_rl PUBLIC Eigen3::Eigen TBB::tbb ogmp::common)

# oneDNN (Debian's libdnnl-dev, optional): learner.gemm = "onednn". Found by its header and
# library rather than its CMake package, which also demands OpenCL's development files. Debian
# builds it on GNU OpenMP; ogmp calls libgomp's omp_set_num_threads (rl/onednn_gemm.cpp) but is
# not compiled with -fopenmp, which would turn on Eigen's own OpenMP threading.
option(OGMP_WITH_ONEDNN "Use oneDNN for learner.gemm = \"onednn\" when it is installed" ON)
if(OGMP_WITH_ONEDNN)
  find_path(OGMP_DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.hpp)
  find_library(OGMP_DNNL_LIBRARY dnnl)
  find_library(OGMP_GOMP_LIBRARY NAMES gomp libgomp.so.1)
endif()
if(OGMP_WITH_ONEDNN AND OGMP_DNNL_INCLUDE_DIR AND OGMP_DNNL_LIBRARY AND OGMP_GOMP_LIBRARY)
  message(STATUS "oneDNN: ${OGMP_DNNL_LIBRARY} (learner.gemm = \"onednn\" available)")
  target_sources(ogmp_rl PRIVATE onednn_gemm.cpp)
  target_include_directories(ogmp_rl SYSTEM PRIVATE ${OGMP_DNNL_INCLUDE_DIR})
  target_link_libraries(ogmp_rl PRIVATE ${OGMP_DNNL_LIBRARY} ${OGMP_GOMP_LIBRARY})
  set(OGMP_HAVE_ONEDNN ON PARENT_SCOPE)
else()
  message(STATUS "oneDNN: off (apt-get install libdnnl-dev); the learner runs Eigen only")
  target_sources(ogmp_rl PRIVATE onednn_gemm_absent.cpp)
  set(OGMP_HAVE_ONEDNN OFF PARENT_SCOPE)
endif()
