# libFuzzer harnesses (clang only), configured by fuzz/run.sh with -DOGMP_FUZZ=ON, which also
# compiles every library with -fsanitize=fuzzer-no-link,address so the fuzzer sees their branches.
function(ogmp_fuzzer target source)
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ${ARGN})
endfunction()

ogmp_fuzzer(urdf_fuzz urdf_fuzz.cpp ogmp::engine)
ogmp_fuzzer(config_fuzz config_fuzz.cpp ogmp::common)
ogmp_fuzzer(checkpoint_fuzz checkpoint_fuzz.cpp ogmp::rl)
