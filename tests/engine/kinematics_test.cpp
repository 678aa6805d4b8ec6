// The btMultiBody built from a URDF has the URDF's kinematics: for random joint angles, every
// Bullet link's COM matches forward kinematics computed link by link from the URDF joints
// (origins, axes, fixed links) with no use of the merged bodies.
#include <catch2/catch.hpp>
#include <map>

#include "common/rng.hpp"
#include "engine/bullet_world.hpp"
#include "engine/world_pool.hpp"
#include "tests/support/task_scene.hpp"

using namespace ogmp::engine;
using ogmp::test::task_scene;

namespace {

// World pose of every URDF link for joint positions q (actuated order), base link at `base`.
std::map<std::string, Eigen::Isometry3d> urdf_fk(const UrdfModel& m, const Eigen::VectorXd& q,
                                                 const Eigen::Isometry3d& base) {
  std::map<std::string, Eigen::Isometry3d> pose;
  pose[m.bodies[0].name] = base;
  // Joints in any order: sweep until every child is placed (the tree is small).
  for (size_t pass = 0; pass < m.joints.size(); ++pass) {
    for (const UrdfJoint& j : m.joints) {
      if (!pose.count(j.parent) || pose.count(j.child)) continue;
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      const int a = m.actuated_index(j.name);
      if (j.type == JointType::kPrismatic) motion.translation() = q(a) * j.axis;
      if (j.type == JointType::kRevolute || j.type == JointType::kContinuous) {
        motion.linear() = Eigen::AngleAxisd(q(a), j.axis).toRotationMatrix();
      }
      pose[j.child] = pose[j.parent] * j.origin * motion;
    }
  }
  return pose;
}

void check_robot(const std::string& name) {
  SceneSpec scene = task_scene(name);
  scene.fixed_base = true;
  WorldPool pool(scene, 1, 7);
  const RobotModel& robot = pool.robot();
  btMultiBody& mb = pool.env_world(0).robot();
  ogmp::Rng rng(3, 4);
  Eigen::VectorXd q(robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) {
    q(j) = rng.uniform(-0.5, 0.5);
    mb.setJointPos(j, btScalar(q(j)));
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = robot.spawn_height;
  const auto pose = urdf_fk(robot.urdf, q, base);
  for (size_t b = 1; b < robot.urdf.bodies.size(); ++b) {
    // COM of the links merged into body b, from the URDF alone.
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    double mass = 0;
    for (const UrdfLink& l : robot.urdf.links) {
      if (robot.urdf.body_of_link(l.name) != int(b)) continue;
      com += l.mass * (pose.at(l.name) * l.com);
      mass += l.mass;
    }
    com /= mass;
    const btVector3 p = mb.localPosToWorld(int(b) - 1, btVector3(0, 0, 0));
    INFO(name << " body " << robot.urdf.bodies[b].name);
    CHECK((Eigen::Vector3d(p.x(), p.y(), p.z()) - com).norm() < 1e-5);  // float Bullet
  }
}

}  // namespace

TEST_CASE("Bullet link COMs match URDF forward kinematics", "[kinematics]") {
  check_robot("hector_v1");          // rotated joint frames, fixed motor links merged
  check_robot("berkeley_humanoid");  // tilted axes
  check_robot("unitree_g1");         // pitched/rolled joint frames, fixed head
  check_robot("unitree_h1");
}

TEST_CASE("the reported base pose is the URDF base link, not its COM", "[kinematics]") {
  SceneSpec scene = task_scene("unitree_h1");  // pelvis COM is 2 cm below its link origin
  WorldPool pool(scene, 1, 7);
  CHECK(pool.state().base_pos(0, 2) == Approx(pool.robot().spawn_height).margin(1e-6));
  CHECK(pool.state().base_quat(0, 0) == Approx(1.0).margin(1e-6));
}
