# The MuJoCo peer of `ogmp bench mujoco` (Debian's libmujoco-dev 2.2). Optional: without it,
# or without the engine, ogmp builds as before and the peer reports itself as skipped.
find_package(mujoco 2.2 QUIET CONFIG)
if(NOT mujoco_FOUND)
  message(STATUS "MuJoCo peer skipped: libmujoco-dev (mujocoConfig.cmake) not found; "
                 "`ogmp bench mujoco` will say so. Install it with tools/bootstrap.sh.")
  return()
endif()
if(NOT TARGET ogmp_engine)
  message(STATUS "MuJoCo peer skipped: it compares against the engine, which is not built")
  return()
endif()

# Debian's export names /usr/include/libqhull_r/, which the package does not install (MuJoCo's
# public headers never include qhull); CMake refuses a missing interface include directory.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing)
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS "${_dir}")
    list(APPEND _mujoco_existing "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing}")

add_library(ogmp_bench_mujoco STATIC mujoco_peer.cpp)
add_library(ogmp::bench_mujoco ALIAS ogmp_bench_mujoco)
target_include_directories(ogmp_bench_mujoco PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_bench_mujoco PUBLIC ogmp::engine ogmp::common PRIVATE mujoco::mujoco)
message(STATUS "MuJoCo peer: mujoco ${mujoco_VERSION}")
