# Catch2 tests, one executable per source folder, every TEST_CASE registered with ctest.
# Tags choose the ctest label: [slow] -> slow (left out of tools/test), [integration] ->
# integration, anything else -> unit.
add_library(ogmp_test_main STATIC test_main.cpp)
target_link_libraries(ogmp_test_main PUBLIC Catch2::Catch2)
# `ogmp_tests` builds every test executable and what they run, and nothing else (no benchmark
# programs): tools/sanitize.sh asan builds it.
add_custom_target(ogmp_tests)

# A test executable that runs the built `ogmp` command depends on it. OGMP_TEST_CLI=OFF leaves
# the command out, and tools_tests (which runs it throughout), for the sanitizer builds: only
# in-process tests run there (the others that run the command are [integration] tests).
option(OGMP_TEST_CLI "Test executables that run the built ogmp command depend on it" ON)
function(ogmp_test_runs_cli target)
  if(OGMP_TEST_CLI)
    add_dependencies(${target} ogmp)
  endif()
endfunction()

# OGMP_TEST_PCH: each test executable parses Catch2, Eigen and the standard headers its files
# share once, as a precompiled header, instead of once per file (about 5 of a test file's 7-13
# CPU s under the sanitizers are that parsing). CI and the sanitizer builds turn it on; off by
# default because a compiler cache does not cache a file that uses a precompiled header unless
# told to (CCACHE_SLOPPINESS, as tools/sanitizer_build.sh sets it).
option(OGMP_TEST_PCH "Precompile the headers the test files share (Catch2, Eigen, std)" OFF)
function(ogmp_test_pch target)
  if(OGMP_TEST_PCH)
    target_precompile_headers(${target} PRIVATE <catch2/catch.hpp> <Eigen/Dense> <cmath>
      <filesystem> <fstream> <functional> <string> <vector>)
  endif()
endfunction()

function(ogmp_test target)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${T_SOURCES})
  add_dependencies(ogmp_tests ${target})
  # Test files share helper names in their anonymous namespaces: one file per unit even where
  # the sanitizer builds join the libraries' sources (CMAKE_UNITY_BUILD).
  set_target_properties(${target} PROPERTIES UNITY_BUILD OFF)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(${target} PRIVATE ogmp_test_main ${T_LIBS})
  ogmp_test_pch(${target})
  target_compile_definitions(${target} PRIVATE
    OGMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    OGMP_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  # --warn NoTests: a ctest entry whose name Catch no longer matches fails instead of passing
  # with nothing run (a ';' in a TEST_CASE name, for one, splits it into a CMake list).
  catch_discover_tests(${target} TEST_SPEC "~[slow]~[integration]~[.]" EXTRA_ARGS --warn NoTests
    PROPERTIES LABELS unit)
  catch_discover_tests(${target} TEST_SPEC "[integration]~[slow]~[.]" TEST_PREFIX "integration: "
    EXTRA_ARGS --warn NoTests PROPERTIES LABELS integration)
  catch_discover_tests(${target} TEST_SPEC "[slow]~[.]" TEST_PREFIX "slow: "
    EXTRA_ARGS --warn NoTests PROPERTIES LABELS slow)
endfunction()

foreach(dir common report oracle rl tasks engine engine_mujoco app tools bench viewer interop mpi)
  if(dir STREQUAL "engine" AND NOT TARGET ogmp_engine)
    continue()
  endif()
  if(dir STREQUAL "engine_mujoco" AND NOT TARGET ogmp_engine_mujoco)
    continue()  # MuJoCo physics is optional (libmujoco-dev)
  endif()
  if(dir STREQUAL "viewer" AND NOT TARGET ogmp_viewer)
    continue()
  endif()
  if(dir STREQUAL "tools" AND NOT OGMP_TEST_CLI)
    continue()  # tests of the `ogmp` command, all of them running it
  endif()
  if(dir STREQUAL "interop" AND NOT TARGET ogmp_interop)
    continue()  # ONNX support is optional (libonnx-dev, libprotobuf-dev)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The threading tests alone, for ThreadSanitizer (tools/sanitize.sh tsan builds only this): the
# world pool's parallel step and its resume, PPO gradients on 1 and 2 threads (Eigen, oneDNN),
# training on 1 and 2 threads. Six sources instead of the three executables' 38: CI's budget.
# Not registered with ctest (the same tests run in their own executables) and not built by
# default.
if(TARGET ogmp_engine AND TARGET ogmp_tasks)
  add_executable(threading_tests EXCLUDE_FROM_ALL
    engine/world_pool_test.cpp
    engine/world_pool_resume_test.cpp
    rl/ppo_test.cpp
    rl/recurrent_ppo_test.cpp
    tasks/training_test.cpp
    tasks/onednn_training_test.cpp)
  set_target_properties(threading_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
    UNITY_BUILD OFF)
  target_link_libraries(threading_tests PRIVATE ogmp_test_main ogmp::engine ogmp::tasks ogmp::rl
    nlohmann_json::nlohmann_json)
  ogmp_test_pch(threading_tests)
  target_compile_definitions(threading_tests PRIVATE
    OGMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" OGMP_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
endif()
