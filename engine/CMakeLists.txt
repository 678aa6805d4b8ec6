# Bullet world pool: URDF -> btMultiBody, scenes, PD actuators, contacts, SoA state.
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake has a broken relative include path, so use pkg-config.
# Single precision by default: it is what Debian's default build and its SSE paths target,
# it halves the per-env memory of the Bullet state, and the analytic tests (pendulum period
# within 1%, free fall) pass in float. OGMP_BULLET_DOUBLE switches to bullet-float64.
option(OGMP_BULLET_DOUBLE "Link Bullet's double-precision build (bullet-float64)" OFF)
if(OGMP_BULLET_DOUBLE)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
else()
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
endif()
# tinyxml (v1) is what urdfdom itself parses with; we use it for a light validation pass that
# gives line numbers and clear messages before urdfdom sees the file.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)

add_library(ogmp_engine
  urdf_model.cpp
  urdf_validate.cpp
  urdf_import.cpp
  mesh_hull.cpp
  robot_model.cpp
  scene.cpp
  state_bounds.cpp
  bullet_globals.cpp
  collision_shapes.cpp
  articulated_response.cpp
  pd_stability.cpp
  link_damping.cpp
  contact_reduction.cpp
  contact_solver.cpp
  contact_solver_sweep.cpp
  filtered_broadphase.cpp
  bullet_world.cpp
  world_pool.cpp
  world_pool_resume.cpp
)
add_library(ogmp::engine ALIAS ogmp_engine)
# The contact rows restate Bullet's float expressions; Debian's Bullet is built for baseline
# x86-64 (no FMA), so contracting them here would make the per-row mode differ from Bullet;
# the same for the PGS sweep, which restates Bullet's iteration.
set_source_files_properties(contact_solver.cpp contact_solver_sweep.cpp PROPERTIES
  COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(ogmp_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(ogmp_engine SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ogmp_engine
  PUBLIC ogmp::common Eigen3::Eigen TBB::tbb PkgConfig::BULLET
  PRIVATE ${urdfdom_LIBRARIES} PkgConfig::TINYXML assimp::assimp)
