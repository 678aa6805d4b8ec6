// The four robot assets: DOF, total mass and joint order as docs/robots.md gives them, and a robot
// TOML that loads (gains for every joint, feet that exist, default pose within the limits).
#include <catch2/catch.hpp>

#include "engine/robot_model.hpp"
#include "engine/urdf_import.hpp"
#include "test_paths.hpp"

using namespace ogmp::engine;

namespace {

struct Expected {
  const char* name;
  int dof;
  double total_mass;  // kg, docs/robots.md: URDF totals
  const char* first_joint;
  const char* last_joint;
};

// docs/robots.md: HECTOR 11.689, Berkeley 16.057, G1 23-DOF rev_1_0 32.107,
// H1 2024-2025 masses 51.60.
const Expected kRobots[] = {
    {"hector_v1", 10, 11.689, "L_hip_joint", "R_toe_joint"},
    {"berkeley_humanoid", 12, 16.057, "LL_HR", "LR_FAA"},
    {"unitree_g1", 23, 32.107, "left_hip_pitch_joint", "right_wrist_roll_joint"},
    {"unitree_h1", 19, 51.602, "left_hip_yaw_joint", "right_elbow_joint"},
};

}  // namespace

TEST_CASE("robot URDFs have the DOF and total mass of docs/robots.md", "[assets]") {
  for (const Expected& e : kRobots) {
    INFO(e.name);
    const UrdfModel m = import_urdf(test::robot_urdf(e.name));
    CHECK(m.dof() == e.dof);
    CHECK(m.total_mass() == Approx(e.total_mass).margin(0.002));
    CHECK(m.actuated(0).name == e.first_joint);
    CHECK(m.actuated(m.dof() - 1).name == e.last_joint);
  }
}

TEST_CASE("robot TOMLs load with gains, feet and a default pose within limits", "[assets]") {
  for (const Expected& e : kRobots) {
    INFO(e.name);
    const auto robot = load_robot(e.name);
    REQUIRE(robot->num_joints() == e.dof);
    REQUIRE(robot->foot_bodies.size() == 2);
    for (int j = 0; j < robot->num_joints(); ++j) {
      INFO(robot->joint_names[j]);
      CHECK(robot->actuators[j].kp > 0);
      CHECK(robot->actuators[j].effort > 0);
      CHECK(robot->default_joint_pos(j) >= robot->joint_lower(j));
      CHECK(robot->default_joint_pos(j) <= robot->joint_upper(j));
    }
    CHECK(robot->nominal_height > 0.3);
    CHECK(robot->tau_max > 0);
    CHECK(robot->qdot_max > 0);
  }
}

TEST_CASE("the G1 joint order follows docs/robots.md", "[assets]") {
  const UrdfModel m = import_urdf(test::robot_urdf("unitree_g1"));
  const std::vector<std::string> expected = {"left_hip_pitch_joint",
                                             "left_hip_roll_joint",
                                             "left_hip_yaw_joint",
                                             "left_knee_joint",
                                             "left_ankle_pitch_joint",
                                             "left_ankle_roll_joint",
                                             "right_hip_pitch_joint",
                                             "right_hip_roll_joint",
                                             "right_hip_yaw_joint",
                                             "right_knee_joint",
                                             "right_ankle_pitch_joint",
                                             "right_ankle_roll_joint",
                                             "waist_yaw_joint",
                                             "left_shoulder_pitch_joint",
                                             "left_shoulder_roll_joint",
                                             "left_shoulder_yaw_joint",
                                             "left_elbow_joint",
                                             "left_wrist_roll_joint",
                                             "right_shoulder_pitch_joint",
                                             "right_shoulder_roll_joint",
                                             "right_shoulder_yaw_joint",
                                             "right_elbow_joint",
                                             "right_wrist_roll_joint"};
  REQUIRE(m.dof() == int(expected.size()));
  for (int j = 0; j < m.dof(); ++j) CHECK(m.actuated(j).name == expected[j]);
}

TEST_CASE("an unknown robot name is refused with the file it looked for", "[assets]") {
  REQUIRE_THROWS_WITH(load_robot("no_such_robot"), Catch::Contains("no robot file"));
}
