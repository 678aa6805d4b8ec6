# Shared utilities every library may use: errors, per-stream RNG, TOML configs, files.
add_library(ogmp_common
  config.cpp
  files.cpp
  stop_request.cpp
  dir_lock.cpp
  file_checks.cpp
  memory_budget.cpp
)
add_library(ogmp::common ALIAS ogmp_common)
target_include_directories(ogmp_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_common PUBLIC tomlplusplus::tomlplusplus)
# Only files.cpp needs the path: a definition on every file would make each object depend on
# the checkout's location (no compiler-cache hits between two checkouts).
set_source_files_properties(files.cpp PROPERTIES COMPILE_DEFINITIONS OGMP_ASSET_DIR="${OGMP_ASSET_DIR}")
