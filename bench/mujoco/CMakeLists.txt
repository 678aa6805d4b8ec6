# The MuJoCo peer of `ogmp bench mujoco` (Debian's libmujoco-dev 2.2). Optional: without it,
# or without the engine, ogmp builds as before and the peer reports itself as skipped.
find_package(mujoco 2.2 QUIET CONFIG)
if(NOT mujoco_FOUND)
  message(STATUS "MuJoCo peer skipped: libmujoco-dev (mujocoConfig.cmake) not found; "
                 "`ogmp bench mujoco` will say so. Install it with tools/bootstrap.sh.")
  return()
endif()
if(NOT TARGET ogmp_engine_mujoco)
  message(STATUS "MuJoCo peer skipped: it checks its models with engine_mujoco, which is not built")
  return()
endif()

include(${CMAKE_SOURCE_DIR}/cmake/mujoco_includes.cmake)
ogmp_drop_missing_mujoco_includes()

add_library(ogmp_bench_mujoco STATIC mujoco_peer.cpp)
add_library(ogmp::bench_mujoco ALIAS ogmp_bench_mujoco)
target_include_directories(ogmp_bench_mujoco PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_bench_mujoco PUBLIC ogmp::engine ogmp::common PRIVATE ogmp::engine_mujoco mujoco::mujoco)
message(STATUS "MuJoCo peer: mujoco ${mujoco_VERSION}")
