#include "engine/link_damping.hpp"

#include <utility>

namespace ogmp::engine {

LinkDamping::LinkDamping(btScalar linear, btScalar angular, int links)
    : linear_(linear), angular_(angular) {
  omega_.resize(links + 1);
  vel_.resize(links + 1);
  world_to_body_.resize(links + 1);
}

void LinkDamping::apply(btMultiBody& body) {
  const int links = body.getNumLinks();
  btAssert(omega_.size() == links + 1);
  // Bullet's link frames sit at each link's centre of mass with principal axes, so vel_ is the
  // centre-of-mass velocity and the inertia is diagonal in the same frame.
  body.compTreeLinkVelocities(&omega_[0], &vel_[0]);
  world_to_body_[0] = body.getWorldToBaseRot();
  for (int i = 0; i < links; ++i) {
    world_to_body_[i + 1] = body.getParentToLocalRot(i) * world_to_body_[body.getParent(i) + 1];
  }

  const auto force = [&](int b, btScalar mass, const btVector3& inertia) {
    const btQuaternion to_world = world_to_body_[b].inverse();
    return std::make_pair(quatRotate(to_world, -linear_ * mass * vel_[b]),
                          quatRotate(to_world, -angular_ * (inertia * omega_[b])));
  };
  const auto [base_force, base_torque] = force(0, body.getBaseMass(), body.getBaseInertia());
  body.addBaseForce(base_force);
  body.addBaseTorque(base_torque);
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const auto [f, t] = force(i + 1, link.m_mass, link.m_inertiaLocal);
    body.addLinkForce(i, f);
    body.addLinkTorque(i, t);
  }
}

}  // namespace ogmp::engine
