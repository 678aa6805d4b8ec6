#pragma once
// One env's Bullet world: the robot as a btMultiBody, the object as a btRigidBody, the static
// terrain, and everything Bullet needs to step them, owned together (declaration order makes
// the world go first on destruction, while the bodies it references are still alive).
//
// EnvWorld knows nothing of batches: WorldPool steps many of them and writes their state.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/collision_shapes.hpp"
#include "engine/link_damping.hpp"
#include "engine/scene.hpp"

namespace ogmp::engine {

// What a collision object is, in its user index 2 (user index 1 holds the robot body index).
enum class ColliderKind : int { kRobot = 1, kObject = 2, kTerrain = 3 };

// Contacts seen at the end of one substep.
struct SubstepContacts {
  bool robot_object = false;
  uint32_t feet = 0;  // bit f: foot f touches the terrain
};

class EnvWorld {
 public:
  EnvWorld(const SceneSpec& scene, const SceneShapes& shapes);
  ~EnvWorld();
  EnvWorld(const EnvWorld&) = delete;
  EnvWorld& operator=(const EnvWorld&) = delete;

  // One physics substep: explicit PD towards `targets` (J, already clamped), the robot's body
  // damping (SceneSpec::link_damping), object drag and rolling resistance, then Bullet's step.
  // Writes the applied torques to `torque_out` (J) and, if given, whether each joint's PD torque
  // was clipped to its limit to `at_limit_out` (J, 0/1). Allocates nothing.
  void substep(const float* targets, float* torque_out, uint8_t* at_limit_out = nullptr);
  // Scans the contact manifolds left by the last substep.
  SubstepContacts contacts() const;

  // Teleports: base link frame pose (URDF base link, not the COM) moving at `base_velocity`
  // (world frame, no rotation), joint positions `q` (J) at rest; the object to `object_pose` at
  // rest. Drops cached contacts.
  void set_state(const btTransform& base_link_pose, const btVector3& base_velocity, const double* q,
                 const btTransform& object_pose);

  // What a teleport leaves of a world's past: Bullet's overlapping pairs, whose order decides
  // the order in which contacts are created and solved (it depends on when each pair first
  // overlapped). As indices into the world's collision objects, two per pair, in Bullet's order.
  void overlapping_pairs(std::vector<int32_t>& out) const;
  // Replaces the world's pairs by `pairs` (from overlapping_pairs, right after a teleport), so
  // that this world continues exactly as the one they were read from. Throws ogmp::Error on an
  // index that names no collision object or a pair Bullet would not form.
  void restore_overlapping_pairs(const std::vector<int32_t>& pairs);
  int num_collision_objects() const { return world_->getNumCollisionObjects(); }
  // The other thing a teleport leaves: the object's world inverse inertia, which Bullet updates
  // only when it integrates (a teleport keeps the one of the orientation before it). Kept as
  // the orientation it was computed from: the object's basis after the last substep before the
  // last teleport (identity if the world has not stepped).
  // Row-major into `out` (9).
  void object_inertia_basis(double* out) const;
  // Makes the object's inertia that of `basis` (9, from object_inertia_basis); call before the
  // teleport of a replay.
  void restore_object_inertia_basis(const double* basis);

  // Base link frame (URDF base link), world.
  btTransform base_link_pose() const;
  // Frame of robot body b (UrdfModel::bodies[b], its top link's URDF frame), world, as Bullet
  // placed it after the last substep or teleport (the colliders' transforms, COM -> link frame).
  btTransform body_pose(int b) const;
  // Velocity of the base link origin and the base angular velocity, world.
  void base_velocity(btVector3& linear, btVector3& angular) const;

  btMultiBody& robot() { return *robot_; }
  const btMultiBody& robot() const { return *robot_; }
  btRigidBody* object() { return object_.get(); }
  const btRigidBody* object() const { return object_.get(); }
  btMultiBodyDynamicsWorld& world() { return *world_; }
  const btMultiBodyConstraintSolver& contact_solver() const { return *solver_; }

 private:
  void build_robot(const SceneShapes& shapes);
  void build_object(const SceneShapes& shapes);
  void build_terrain(const SceneShapes& shapes);
  // The object's rolling resistance (ObjectSpec::rolling_resistance), from the contacts of the
  // last substep.
  void apply_rolling_resistance();
  // Whether the object touches the terrain, and the contact normal (pointing at the object).
  bool object_terrain_normal(btVector3& normal) const;

  const SceneSpec& scene_;
  const RobotModel& model_;
  btTransform base_com_from_link_;  // inverse of the base's inertial frame
  btScalar dt_;
  btScalar object_drag_;
  btScalar rolling_torque_;        // C_rr m |g| r: the rolling-resistance torque on level ground
  btVector3 gravity_dir_;          // unit vector along gravity (zero without gravity)
  LinkDamping link_damping_;       // the robot's body damping, where the scene applies it
  std::vector<int> foot_of_body_;  // body index -> foot index, -1 if not a foot

  // Bullet machinery, then bodies, then the world (destroyed first).
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBody> robot_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
  std::unique_ptr<btRigidBody> object_;
  std::vector<std::unique_ptr<btRigidBody>> terrain_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  btMatrix3x3 inertia_basis_ = btMatrix3x3::getIdentity();
  bool stepped_since_teleport_ = false;
  // Scratch for forward kinematics on teleport (sized once).
  btAlignedObjectArray<btQuaternion> scratch_rot_;
  btAlignedObjectArray<btVector3> scratch_pos_;
};

}  // namespace ogmp::engine
