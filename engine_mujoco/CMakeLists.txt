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

include(${CMAKE_SOURCE_DIR}/cmake/mujoco_includes.cmake)
ogmp_drop_missing_mujoco_includes()

add_library(ogmp_engine_mujoco STATIC
  mjcf_scene.cpp
  mujoco_robot_check.cpp
  mujoco_pool.cpp
)
add_library(ogmp::engine_mujoco ALIAS ogmp_engine_mujoco)
target_include_directories(ogmp_engine_mujoco PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_engine_mujoco PUBLIC ogmp::engine ogmp::common TBB::tbb
  PRIVATE mujoco::mujoco PkgConfig::ENGINE_MUJOCO_TINYXML)
message(STATUS "MuJoCo physics: mujoco ${mujoco_VERSION}")
