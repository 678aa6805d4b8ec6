ogmp_test(rl_tests SOURCES
  gradient_check.hpp
  mlp_test.cpp
  recurrent_check.hpp
  mlp_check.hpp
  lstm_test.cpp
  lstm_cell_test.cpp
  gru_test.cpp
  trajectories_test.cpp
  recurrent_ppo_test.cpp
  gaussian_test.cpp
  ppo_test.cpp
  gae_test.cpp
  evaluation_test.cpp
  mode_switched_policy_test.cpp
  sampled_action_controller_test.cpp
  prepacked_gemm_test.cpp
  normalizer_test.cpp
  checkpoint_test.cpp
  checkpoint_files_test.cpp
  episode_statistics_test.cpp
  onednn_gemm_test.cpp
  bf16_rounding_test.cpp
  LIBS ogmp::rl)
# bf16 where oneDNN's instruction set has no bf16 dot products: capped to AVX-512 without them,
# learner.precision = "bf16" must fall back to f32 (on any CPU, also one with AVX512-BF16).
add_test(NAME "onednn: bf16 falls back to f32 under ONEDNN_MAX_CPU_ISA=AVX512_CORE"
  COMMAND rl_tests "[onednn-fallback]" --warn NoTests)
set_tests_properties("onednn: bf16 falls back to f32 under ONEDNN_MAX_CPU_ISA=AVX512_CORE"
  PROPERTIES ENVIRONMENT "ONEDNN_MAX_CPU_ISA=AVX512_CORE" LABELS unit)
