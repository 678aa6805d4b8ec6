cmake_minimum_required(VERSION 3.25)
project(ogmp VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: users benchmark and train with this build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The instruction set, -march=<OGMP_ARCH>. "native" (default): this host's vector units (AVX-512
# where it has them), the fastest build (docs/performance.md, "Native against a fixed
# instruction set"). A fixed level such as x86-64-v3 compiles the same arithmetic for every machine
# of that level, so a run reproduces bit for bit on any of them (README, "Reproducibility");
# empty: the compiler's default (baseline x86-64).
set(OGMP_ARCH "native" CACHE STRING "Instruction set: -march=<value>; empty for the compiler's default")
option(OGMP_BUILD_TESTS "Build the Catch2 tests" ON)
option(OGMP_WITH_ENGINE "Build the Bullet engine and the tasks on it" ON)
option(OGMP_WITH_MPI "Data-parallel training over MPI ranks where MPI is found (mpirun -np R ogmp train)" ON)
option(OGMP_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; see fuzz/run.sh)" OFF)

option(OGMP_WERROR "Treat warnings in ogmp's own code as errors (CI turns it on)" OFF)
add_compile_options(-Wall -Wextra)
if(OGMP_WERROR)
  add_compile_options(-Werror)
endif()
if(OGMP_ARCH)
  add_compile_options(-march=${OGMP_ARCH})
endif()
# GCC 12 reports false positives inside Eigen's vector kernels (intrinsics built on
# _mm512_undefined_ps, and 128/512-bit loads it cannot prove in bounds for tiny fixed-size
# vectors such as Vector2f). They come from the compiler's own intrinsic headers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  add_compile_options(-Wno-maybe-uninitialized -Wno-array-bounds)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# MPI is optional: without it ogmp trains in one process (common/communicator.hpp).
set(OGMP_HAVE_MPI OFF)
if(OGMP_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(OGMP_HAVE_MPI ON)
    message(STATUS "MPI: on (${MPI_CXX_LIBRARY_VERSION_STRING}); mpirun: ${MPIEXEC_EXECUTABLE}")
  else()
    message(STATUS "MPI: off (not found; apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()

# Where the assets live, baked in so that `build/bin/ogmp` works from any directory.
set(OGMP_ASSET_DIR "${CMAKE_SOURCE_DIR}/assets" CACHE PATH "Directory holding robots/, objects/ and tasks/")

add_subdirectory(common)
add_subdirectory(report)
add_subdirectory(oracle)
add_subdirectory(rl)
if(OGMP_WITH_ENGINE AND EXISTS ${CMAKE_SOURCE_DIR}/engine/CMakeLists.txt)
  add_subdirectory(engine)
endif()
# MuJoCo behind the engine's pool interface, for sim-to-sim evaluation (optional: libmujoco-dev).
if(TARGET ogmp_engine AND EXISTS ${CMAKE_SOURCE_DIR}/engine_mujoco/CMakeLists.txt)
  add_subdirectory(engine_mujoco)
endif()
add_subdirectory(tasks)
# The replay viewer draws engine scenes, so it exists where the engine does (and zlib, for its
# PNG writer); without it ogmp has no `view` verb and no --html/--png/--video on `play`.
find_package(ZLIB)
if(TARGET ogmp_engine AND ZLIB_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/viewer/CMakeLists.txt)
  add_subdirectory(viewer)
elseif(TARGET ogmp_engine)
  message(STATUS "Replay viewer: off (zlib not found; apt-get install zlib1g-dev)")
endif()
add_subdirectory(app)
add_subdirectory(interop)
add_subdirectory(tools)
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(OGMP_FUZZ)
  add_subdirectory(fuzz)
endif()

if(OGMP_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
