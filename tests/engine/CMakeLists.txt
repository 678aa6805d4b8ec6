# Engine tests: URDF import, physics against analytic results, PD actuation, the four robots
# standing, the world pool (determinism, resets, faults, contacts), and the inspect command.
ogmp_test(engine_tests
  SOURCES
    urdf_import_test.cpp
    urdf_errors_test.cpp
    urdf_strict_test.cpp
    asset_files_strict_test.cpp
    robot_assets_test.cpp
    actuator_profile_test.cpp
    link_damping_test.cpp
    kinematics_test.cpp
    physics_test.cpp
    pd_actuator_test.cpp
    pd_stability_test.cpp
    standing_test.cpp
    world_pool_test.cpp
    world_pool_resume_test.cpp
    contact_solver_test.cpp
    contact_solver_sweep_test.cpp
    contact_reduction_test.cpp
    filtered_broadphase_test.cpp
    inspect_command_test.cpp
  LIBS ogmp::engine nlohmann_json::nlohmann_json)
# The sweep test states Bullet's float sums; like the sweep itself, without FMA contraction.
set_source_files_properties(contact_solver_sweep_test.cpp PROPERTIES COMPILE_OPTIONS
  -ffp-contract=off)
# The inspect test runs the built `ogmp` command.
ogmp_test_runs_cli(engine_tests)
