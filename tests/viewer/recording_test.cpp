// Recordings hold what the engine computed: each step's body poses are the world pool's (and
// the base's is the pool state's base pose), checked against forward kinematics done here by
// hand from the joint angles; the scene geometry holds every body, the hulls and the slope.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "common/config.hpp"
#include "engine/urdf_import.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"
#include "viewer/replay_recording.hpp"
#include "viewer/scene_geometry.hpp"

using namespace ogmp;
using nlohmann::json;

namespace {

tasks::LocoManipulationSettings settings(const std::string& task, const std::string& robot) {
  Config c = tasks::load_task_config(task);
  c.set("robot=" + robot);
  tasks::LocoManipulationSettings s = tasks::LocoManipulationSettings::from_config(c);
  s.num_envs = 2;
  s.random_initial_episode_length = false;
  return s;
}

Eigen::Isometry3d pose_of(const json& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << p[0].get<double>(), p[1].get<double>(), p[2].get<double>();
  t.linear() = Eigen::Quaterniond(p[3].get<double>(), p[4].get<double>(), p[5].get<double>(),
                                  p[6].get<double>())
                   .normalized()
                   .toRotationMatrix();
  return t;
}

}  // namespace

TEST_CASE("recorded link poses are the engine's, step by step", "[viewer][recording]") {
  tasks::LocoManipulationEnv env(settings("soccer-kick", "berkeley_humanoid"));
  env.set_evaluation(true);
  env.reset(11);
  const engine::WorldPool& pool = env.bullet_pool();
  const engine::UrdfModel& urdf = pool.robot().urdf;
  Eigen::MatrixXf actions = Eigen::MatrixXf::Zero(env.spec().action_dim, 2);
  std::vector<engine::FramePose> engine_poses;
  for (int step = 0; step < 6; ++step) {
    for (int j = 0; j < actions.rows(); ++j)
      actions(j, 1) = actions(j, 0) = 0.3f * std::sin(0.7f * step + j);
    env.step(actions);
    // Through the text of the file, as `ogmp view` reads it.
    const json frame = json::parse(viewer::frame_poses(pool, 1).dump());
    pool.body_poses(1, engine_poses);
    REQUIRE(frame["links"].size() == urdf.bodies.size());
    for (size_t b = 0; b < urdf.bodies.size(); ++b) {
      const json& p = frame["links"][b];
      for (int k = 0; k < 3; ++k) CHECK(p[k].get<float>() == engine_poses[b].position[k]);
      for (int k = 0; k < 4; ++k) CHECK(p[3 + k].get<float>() == engine_poses[b].quat[k]);
    }
    // The base body is the pool state's base pose.
    const auto& st = pool.state();
    for (int k = 0; k < 3; ++k) CHECK(frame["links"][0][k].get<float>() == st.base_pos(1, k));
    for (int k = 0; k < 4; ++k) CHECK(frame["links"][0][3 + k].get<float>() == st.base_quat(1, k));
    for (int k = 0; k < 3; ++k) CHECK(frame["object"][k].get<float>() == st.object_pos(1, k));

    // Forward kinematics by hand: parent pose * joint origin * rotation about the joint axis.
    for (size_t b = 1; b < urdf.bodies.size(); ++b) {
      const engine::Body& body = urdf.bodies[b];
      const engine::UrdfJoint& joint = urdf.joints[size_t(body.joint)];
      const double q = st.joint_pos(1, int(b) - 1);
      const Eigen::Isometry3d expected = pose_of(frame["links"][size_t(body.parent)]) *
                                         body.joint_origin * Eigen::AngleAxisd(q, joint.axis);
      const Eigen::Isometry3d got = pose_of(frame["links"][b]);
      INFO("step " << step << " body " << body.name);
      CHECK((got.translation() - expected.translation()).norm() < 2e-4);
      CHECK(Eigen::AngleAxisd(got.linear().transpose() * expected.linear()).angle() < 2e-3);
    }
  }
}

TEST_CASE("the scene geometry draws every body, the ball and the flat ground",
          "[viewer][recording]") {
  tasks::LocoManipulationEnv env(settings("soccer-kick", "berkeley_humanoid"));
  env.reset(1);
  const json scene = viewer::scene_json(env.bullet_pool());
  const auto& bodies = scene["robot"]["bodies"];
  REQUIRE(bodies.size() == env.pool().robot().urdf.bodies.size());
  for (const auto& b : bodies)
    CHECK(b["shapes"].size() >= 1);                // geometry, or bones where the URDF has none
  CHECK(bodies[0]["shapes"][0]["type"] == "box");  // the torso's box
  CHECK(bodies[0]["shapes"][0]["size"][1].get<double>() == Approx(0.25));
  CHECK(scene["robot"]["name"] == "berkeley_humanoid");
  REQUIRE(scene["object"]["shapes"].size() == 1);
  CHECK(scene["object"]["shapes"][0]["type"] == "sphere");
  CHECK(scene["terrain"]["type"] == "plane");
  REQUIRE(scene["terrain"]["pieces"].size() == 1);
  CHECK(scene["terrain"]["pieces"][0]["type"] == "plane");
}

TEST_CASE("a move-box-slope recording includes the slope", "[viewer][recording]") {
  tasks::LocoManipulationSettings s = settings("move-box-slope", "berkeley_humanoid");
  tasks::LocoManipulationEnv env(s);
  env.reset(1);
  const json terrain = viewer::scene_json(env.bullet_pool())["terrain"];
  CHECK(terrain["type"] == "slope");
  CHECK(terrain["slope"]["angle"].get<double>() == Approx(10.0 * M_PI / 180.0));
  // The ground plane, the ramp (4 m along the incline, 6 m wide, tilted 10 degrees about y)
  // and the plateau (4 m long, as high as the ramp's top: 4 sin 10 deg = 0.695 m).
  REQUIRE(terrain["pieces"].size() == 3);
  const json& ramp = terrain["pieces"][1];
  CHECK(ramp["type"] == "box");
  CHECK(ramp["size"][0].get<double>() == Approx(4.0).margin(0.01));
  CHECK(ramp["size"][1].get<double>() == Approx(6.0).margin(0.01));
  const double qw = ramp["pose"]["quat"][0], qy = ramp["pose"]["quat"][2];
  CHECK(std::abs(2 * std::atan2(qy, qw)) == Approx(10.0 * M_PI / 180.0).margin(1e-5));
  const json& plateau = terrain["pieces"][2];
  CHECK(plateau["size"][0].get<double>() == Approx(4.0).margin(0.01));
  CHECK(plateau["size"][2].get<double>() ==
        Approx(4.0 * std::sin(10.0 * M_PI / 180.0)).margin(0.01));
  CHECK(viewer::scene_json(env.bullet_pool())["object"]["shapes"][0]["type"] == "box");
}

TEST_CASE("a mesh is drawn as its convex hull, triangulated", "[viewer][recording]") {
  // merge.urdf's mesh is a cube (cube.obj, scaled 0.5): its hull has 8 corners, 12 triangles.
  const engine::UrdfModel urdf =
      engine::import_urdf(std::string(OGMP_SOURCE_DIR) + "/tests/engine/data/merge.urdf");
  engine::RobotModel robot;
  robot.name = "merge";
  robot.urdf = urdf;
  const json geometry = viewer::robot_geometry(robot);
  const json* hull = nullptr;
  for (const auto& b : geometry["bodies"])
    for (const auto& s : b["shapes"])
      if (s["type"] == "hull") hull = &s;
  REQUIRE(hull != nullptr);
  CHECK((*hull)["vertices"].size() == 8);
  CHECK((*hull)["triangles"].size() == 12);
  for (const auto& v : (*hull)["vertices"])
    for (const auto& c : v) CHECK(std::abs(c.get<double>()) == Approx(0.25).margin(0.02));
}
