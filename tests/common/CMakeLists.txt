ogmp_test(common_tests SOURCES config_test.cpp rng_test.cpp files_test.cpp bytes_test.cpp
  name_pattern_test.cpp
  LIBS ogmp::common)
