# The engine's physics-pool interface on MuJoCo (Debian's libmujoco-dev 2.2): the Bullet-trained
# policies evaluated with MuJoCo stepping the robot and object (`ogmp eval --physics mujoco`).
# Optional: without MuJoCo, or without the engine, ogmp builds as before and --physics mujoco
# says what is missing. May use common and engine only; the engine knows nothing of MuJoCo.
find_package(mujoco 2.2 QUIET CONFIG)
if(NOT mujoco_FOUND)
  message(STATUS "MuJoCo physics skipped: libmujoco-dev (mujocoConfig.cmake) not found; "
                 "`ogmp eval --physics mujoco` will say so. Install it with tools/bootstrap.sh.")
  return()
endif()
if(NOT TARGET ogmp_engine)
  message(STATUS "MuJoCo physics skipped: it implements the engine's pool, which is not built")
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(ENGINE_MUJOCO_TINYXML REQUIRED IMPORTED_TARGET tinyxml)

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

add_library(ogmp_engine_mujoco STATIC
  mjcf_scene.cpp
  mujoco_pool.cpp
)
add_library(ogmp::engine_mujoco ALIAS ogmp_engine_mujoco)
target_include_directories(ogmp_engine_mujoco PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_engine_mujoco PUBLIC ogmp::engine ogmp::common TBB::tbb
  PRIVATE mujoco::mujoco PkgConfig::ENGINE_MUJOCO_TINYXML)
message(STATUS "MuJoCo physics: mujoco ${mujoco_VERSION}")
