# Shared utilities every library may use: errors, per-stream RNG, TOML configs, files.
add_library(ogmp_common
  config.cpp
  config_keys.cpp
  name_pattern.cpp
  files.cpp
  stop_request.cpp
  dir_lock.cpp
  file_checks.cpp
  memory_budget.cpp
  world_communicator.cpp
)
add_library(ogmp::common ALIAS ogmp_common)
target_include_directories(ogmp_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_common PUBLIC tomlplusplus::tomlplusplus Eigen3::Eigen)
# Data-parallel training over MPI ranks (common/mpi_communicator.hpp), where MPI is installed.
if(OGMP_HAVE_MPI)
  target_sources(ogmp_common PRIVATE mpi_communicator.cpp)
  target_link_libraries(ogmp_common PUBLIC MPI::MPI_CXX)
  # The C API only: Open MPI's deprecated C++ bindings are not used.
  target_compile_definitions(ogmp_common PRIVATE OGMP_HAVE_MPI OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
# Only files.cpp needs the path: a definition on every file would make each object depend on
# the checkout's location (no compiler-cache hits between two checkouts).
set_source_files_properties(files.cpp PROPERTIES COMPILE_DEFINITIONS OGMP_ASSET_DIR="${OGMP_ASSET_DIR}")
