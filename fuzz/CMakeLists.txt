# libFuzzer harnesses (clang only), configured with -DOGMP_FUZZ=ON by tools/sanitizer_build.sh
# (build-asan/), which compiles every library with -fsanitize=fuzzer-no-link,address,undefined
# so that the fuzzer sees their branches; only the harnesses link libFuzzer (-fsanitize=fuzzer).
function(ogmp_fuzzer target source)
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ${ARGN})
endfunction()

ogmp_fuzzer(config_fuzz config_fuzz.cpp ogmp::common)
ogmp_fuzzer(checkpoint_fuzz checkpoint_fuzz.cpp ogmp::rl)
if(TARGET ogmp_engine)
  ogmp_fuzzer(urdf_fuzz urdf_fuzz.cpp ogmp::engine)
  ogmp_fuzzer(assets_fuzz assets_fuzz.cpp ogmp::engine)
endif()
if(TARGET ogmp_interop)
  ogmp_fuzzer(onnx_fuzz onnx_fuzz.cpp ogmp::interop)
  # Writes fuzz/corpus/onnx/ (small exported policies); a plain program, not a harness.
  add_executable(make_onnx_seeds make_onnx_seeds.cpp)
  set_target_properties(make_onnx_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  target_link_libraries(make_onnx_seeds PRIVATE ogmp::interop)
endif()
