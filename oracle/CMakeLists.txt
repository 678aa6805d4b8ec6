# Hybrid-automaton oracles: modes, ranks, guards, reference dynamics, rho bounds, preference.
# Knows nothing of the engine or the learner.
add_library(ogmp_oracle
  hybrid_automaton.cpp
  reach_avoid_oracle.cpp
  reach_manipulate_detach.cpp
)
add_library(ogmp::oracle ALIAS ogmp_oracle)
target_include_directories(ogmp_oracle PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_oracle PUBLIC Eigen3::Eigen ogmp::common)
