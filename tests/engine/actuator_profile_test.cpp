// Actuator profiles: `load_robot(robot, "reference")` takes kp and kd from the robot file's
// [actuator_profiles.reference] for the groups it names and keeps everything else; bad
// profiles are refused naming the file and what is wrong.
#include <catch2/catch.hpp>
#include <fstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/robot_model.hpp"
#include "test_paths.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using namespace ogmp::engine;
using Catch::Matchers::Contains;

namespace {

const JointActuator& actuator(const RobotModel& r, const std::string& joint) {
  for (int j = 0; j < r.num_joints(); ++j)
    if (r.joint_names[j] == joint) return r.actuators[j];
  FAIL("no joint " << joint);
  return r.actuators[0];
}

// berkeley_humanoid.toml with `extra` appended, its URDF named by absolute path.
std::string robot_file(const ogmp::test::TempDir& dir, const std::string& extra) {
  const std::string src = std::string(OGMP_SOURCE_DIR) + "/assets/robots/berkeley_humanoid.toml";
  std::string text = read_file(src);
  const std::string line = "urdf = \"berkeley_humanoid.urdf\"";
  text.replace(text.find(line), line.size(),
               "urdf = \"" + engine::test::robot_urdf("berkeley_humanoid") + "\"");
  const auto path = dir / "bh.toml";
  write_file_atomic(path, text + "\n" + extra);
  return path.string();
}

}  // namespace

TEST_CASE("the reference actuator profile of Berkeley Humanoid has the authors' gains",
          "[assets]") {
  const auto ours = load_robot("berkeley_humanoid");
  const auto ref = load_robot("berkeley_humanoid", "reference");
  CHECK(ours->actuator_profile == "default");
  CHECK(ref->actuator_profile == "reference");
  // The authors' Isaac Lab configuration: hips 10 / 1.5, HFE and KFE 15 / 1.5, ankles 1 / 0.01.
  const struct {
    const char* joint;
    double kp, kd;
  } expected[] = {{"LL_HR", 10, 1.5},  {"LR_HAA", 10, 1.5}, {"LL_HFE", 15, 1.5},
                  {"LR_KFE", 15, 1.5}, {"LL_FFE", 1, 0.01}, {"LR_FAA", 1, 0.01}};
  for (const auto& e : expected) {
    INFO(e.joint);
    const JointActuator& a = actuator(*ref, e.joint);
    const JointActuator& b = actuator(*ours, e.joint);
    CHECK(a.kp == e.kp);
    CHECK(a.kd == e.kd);
    // Everything but the gains is the motor's and stays.
    CHECK(a.effort == b.effort);
    CHECK(a.saturation == b.saturation);
    CHECK(a.armature == b.armature);
    CHECK(a.static_friction == b.static_friction);
    CHECK(a.dynamic_friction == b.dynamic_friction);
    CHECK(a.velocity_limit == b.velocity_limit);
  }
  CHECK(actuator(*ours, "LR_KFE").kp == 100.0);  // our own gains where no profile is named
}

TEST_CASE("the reference actuator profile of HECTOR v1 has the reference's 30 / 0.5 everywhere",
          "[assets]") {
  const auto ours = load_robot("hector_v1");
  const auto ref = load_robot("hector_v1", "reference");
  for (int j = 0; j < ref->num_joints(); ++j) {
    INFO(ref->joint_names[j]);
    CHECK(ref->actuators[j].kp == 30.0);
    CHECK(ref->actuators[j].kd == 0.5);
    CHECK(ref->actuators[j].effort == 33.5);
    CHECK(ref->actuators[j].armature == ours->actuators[j].armature);
  }
  CHECK(actuator(*ours, "L_calf_joint").kp == 150.0);  // ours where no profile is named
}

TEST_CASE("the reference actuator profile of Unitree H1 has the reference's H1_DC gains",
          "[assets]") {
  const auto ours = load_robot("unitree_h1");
  const auto ref = load_robot("unitree_h1", "reference");
  // H1_DC (docs/reference-settings.md): legs and torso 80 / 1, ankles 5 / 0.1, arms 5 / 0.1;
  // effort limits and armature stay ours (the URDF's and Unitree's MJCF).
  for (const char* j :
       {"left_hip_yaw_joint", "right_hip_pitch_joint", "left_knee_joint", "torso_joint"}) {
    INFO(j);
    CHECK(actuator(*ref, j).kp == 80.0);
    CHECK(actuator(*ref, j).kd == 1.0);
  }
  for (const char* j : {"left_ankle_joint", "right_ankle_joint", "left_elbow_joint"}) {
    INFO(j);
    CHECK(actuator(*ref, j).kp == 5.0);
    CHECK(actuator(*ref, j).kd == 0.1);
  }
  for (int j = 0; j < ref->num_joints(); ++j) {
    INFO(ref->joint_names[j]);
    CHECK(ref->actuators[j].effort == ours->actuators[j].effort);
    CHECK(ref->actuators[j].armature == ours->actuators[j].armature);
  }
  CHECK(actuator(*ref, "left_ankle_joint").effort == 40.0);
  CHECK(actuator(*ours, "left_ankle_joint").kp == 600.0);  // ours where no profile is named
}

TEST_CASE("the reference actuator profile of Unitree G1 has the reference's G1_DC gains",
          "[assets]") {
  const auto ours = load_robot("unitree_g1");
  const auto ref = load_robot("unitree_g1", "reference");
  // G1_DC (docs/reference-settings.md): legs and waist 50 / 1, ankles 1 / 0.1, arms 0.1 / 0.01.
  for (const char* j :
       {"left_hip_yaw_joint", "right_hip_pitch_joint", "left_knee_joint", "waist_yaw_joint"}) {
    INFO(j);
    CHECK(actuator(*ref, j).kp == 50.0);
    CHECK(actuator(*ref, j).kd == 1.0);
  }
  for (const char* j : {"left_ankle_pitch_joint", "right_ankle_roll_joint"}) {
    INFO(j);
    CHECK(actuator(*ref, j).kp == 1.0);
    CHECK(actuator(*ref, j).kd == 0.1);
  }
  CHECK(actuator(*ref, "left_elbow_joint").kp == 0.1);
  for (int j = 0; j < ref->num_joints(); ++j) {
    INFO(ref->joint_names[j]);
    CHECK(ref->actuators[j].effort == ours->actuators[j].effort);
    CHECK(ref->actuators[j].armature == ours->actuators[j].armature);
  }
  CHECK(actuator(*ours, "left_ankle_pitch_joint").kp == 200.0);  // ours where none is named
}

TEST_CASE("bad actuator profiles are refused naming the file and the key", "[assets][bad_input]") {
  ogmp::test::TempDir dir;
  CHECK_THROWS_WITH(load_robot("berkeley_humanoid", "stiff"),
                    Contains("berkeley_humanoid.toml") &&
                        Contains("no actuator profile 'stiff' (known: default, reference)"));
  CHECK_THROWS_WITH(
      load_robot(robot_file(dir, "[actuator_profiles.soft.elbow]\nkp = 1.0\n"), "soft"),
      Contains("bh.toml") && Contains("'actuator_profiles.soft.elbow' names no [actuators.elbow]"));
  CHECK_THROWS_WITH(
      load_robot(robot_file(dir, "[actuator_profiles.soft.knee]\narmature = 1.0\n"), "soft"),
      Contains("'actuator_profiles.soft.knee.armature': a profile sets only kp, kd and effort"));
  CHECK_THROWS_WITH(
      load_robot(robot_file(dir, "[actuator_profiles.soft.knee]\neffort = -2.0\n"), "soft"),
      Contains("actuator_profiles.soft.knee.effort"));
  CHECK_THROWS_WITH(
      load_robot(robot_file(dir, "[actuator_profiles.soft.knee]\nkp = -1.0\n"), "soft"),
      Contains("actuator_profiles.soft.knee.kp"));
  // A profile that names nothing wrong loads, with its gain where it says.
  const auto soft =
      load_robot(robot_file(dir, "[actuator_profiles.soft.knee]\nkp = 7.0\n"), "soft");
  CHECK(actuator(*soft, "LL_KFE").kp == 7.0);
  CHECK(actuator(*soft, "LL_KFE").kd == 1.5);
}

TEST_CASE("the urdf_ankles profile of Unitree G1 gives its ankles the URDF's effort limit",
          "[assets]") {
  const auto ours = load_robot("unitree_g1");
  const auto urdf = load_robot("unitree_g1", "urdf_ankles");
  // docs/robots.md: the 23-DOF G1 URDF limits its ankles to 35 N·m; ours (the reference's) 20.
  for (const char* j : {"left_ankle_pitch_joint", "right_ankle_pitch_joint",
                        "left_ankle_roll_joint", "right_ankle_roll_joint"}) {
    INFO(j);
    CHECK(actuator(*ours, j).effort == 20.0);
    CHECK(actuator(*urdf, j).effort == 35.0);
    CHECK(actuator(*urdf, j).kp == actuator(*ours, j).kp);
    CHECK(actuator(*urdf, j).kd == actuator(*ours, j).kd);
  }
  // Every other joint, and the ankles' gains and armature, as ours.
  for (int j = 0; j < ours->num_joints(); ++j) {
    INFO(ours->joint_names[j]);
    CHECK(urdf->actuators[j].kp == ours->actuators[j].kp);
    CHECK(urdf->actuators[j].kd == ours->actuators[j].kd);
    CHECK(urdf->actuators[j].armature == ours->actuators[j].armature);
    if (ours->joint_names[j].find("ankle") == std::string::npos)
      CHECK(urdf->actuators[j].effort == ours->actuators[j].effort);
  }
}
