# Shared utilities every library may use: errors, per-stream RNG, TOML configs, files.
add_library(ogmp_common
  config.cpp
  files.cpp
)
add_library(ogmp::common ALIAS ogmp_common)
target_include_directories(ogmp_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_common PUBLIC tomlplusplus::tomlplusplus)
target_compile_definitions(ogmp_common PUBLIC OGMP_ASSET_DIR="${OGMP_ASSET_DIR}")
