// Every robot stands at its default pose under its own PD gains (robot TOML) for 5 s: the base
// height stays within 5% of nominal and the base stays upright, with either contact solver.
#include <catch2/catch.hpp>

#include "engine/world_pool.hpp"
#include "tests/support/task_scene.hpp"

using namespace ogmp::engine;
using ogmp::test::task_scene;

namespace {

void check_stands(const std::string& name, ContactSolverKind solver) {
  SceneSpec scene = task_scene(name);
  scene.contact_solver = solver;
  WorldPool pool(scene, 1, 11);
  const RobotModel& robot = pool.robot();
  RowArrayXXf targets(1, robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) targets(0, j) = float(robot.default_joint_pos(j));
  const int steps = int(5.0 / pool.env_dt());
  float z_min = 1e9f, z_max = -1e9f, upright_min = 1;
  for (int k = 0; k < steps; ++k) {
    pool.step(targets);
    if (k * pool.env_dt() < 0.5) continue;  // the drop from the spawn height settles first
    z_min = std::min(z_min, pool.state().base_pos(0, 2));
    z_max = std::max(z_max, pool.state().base_pos(0, 2));
    upright_min = std::min(upright_min, -pool.state().projected_gravity(0, 2));
  }
  INFO(name << " (" << contact_solver_name(solver) << "): base z " << z_min << ".." << z_max
            << ", nominal " << robot.nominal_height);
  CHECK(pool.counters().unstable_resets == 0);
  CHECK(z_min > 0.95 * robot.nominal_height);
  CHECK(z_max < 1.05 * robot.nominal_height);
  CHECK(upright_min > 0.98);  // tilt below ~11 deg
  CHECK(pool.state().foot_contact(0, 0) == 1);
  CHECK(pool.state().foot_contact(0, 1) == 1);
}

}  // namespace

TEST_CASE("HECTOR v1 stands for 5 s", "[standing]") {
  check_stands("hector_v1", ContactSolverKind::kBullet);
  check_stands("hector_v1", ContactSolverKind::kShared);
}
TEST_CASE("Berkeley Humanoid stands for 5 s", "[standing]") {
  check_stands("berkeley_humanoid", ContactSolverKind::kBullet);
  check_stands("berkeley_humanoid", ContactSolverKind::kShared);
}
TEST_CASE("Unitree G1 stands for 5 s", "[standing]") {
  check_stands("unitree_g1", ContactSolverKind::kBullet);
  check_stands("unitree_g1", ContactSolverKind::kShared);
}
TEST_CASE("Unitree H1 stands for 5 s", "[standing]") {
  check_stands("unitree_h1", ContactSolverKind::kBullet);
  check_stands("unitree_h1", ContactSolverKind::kShared);
}
