ogmp_test(oracle_tests SOURCES hybrid_automaton_test.cpp rho_bound_test.cpp reach_avoid_oracle_test.cpp reach_manipulate_detach_test.cpp LIBS ogmp::oracle)
