#pragma once
// Body damping of an articulated robot, as a rigid body's `linear_damping` and
// `angular_damping` in Isaac Lab / PhysX: every link (and the base) feels
//   f = -linear * m * v_com      and      tau = -angular * I * omega,
// so a link moving alone decays as v(t) = v0 exp(-linear t). PhysX scales each body's velocity
// by (1 - d dt) per step; the forces here are the same to first order in dt and go through the
// articulated-body step like any applied force. I is the link's own inertia: the rotor inertia
// (armature) that RobotModel adds to a link about its joint axis is a joint-space term in PhysX
// and MuJoCo, not a body's, so it is taken out again. The reference implementation sets
// 1.0 / 1.0 on its G1 (docs/robots.md).
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <vector>

namespace ogmp::engine {

class LinkDamping {
 public:
  LinkDamping() = default;  // none
  // For a body with one link per entry of `armature` besides its base; `armature[i]` is the
  // rotor inertia RobotModel added to link i about its joint axis.
  LinkDamping(btScalar linear, btScalar angular, const std::vector<double>& armature);

  bool active() const { return linear_ > 0 || angular_ > 0; }

  // Adds the damping forces and torques of `body`'s current velocities to its applied forces
  // (world frame, at each centre of mass), for the next step. `body` has the links this was made
  // for; allocates nothing.
  void apply(btMultiBody& body);

 private:
  btScalar linear_ = 0, angular_ = 0;
  // Per body (base first): velocities in the body's own frame, world-to-body rotations.
  btAlignedObjectArray<btVector3> omega_, vel_;
  btAlignedObjectArray<btQuaternion> world_to_body_;
  std::vector<btScalar> armature_;  // per link
};

}  // namespace ogmp::engine
