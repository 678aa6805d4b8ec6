#include "engine/link_damping.hpp"

namespace ogmp::engine {

LinkDamping::LinkDamping(btScalar linear, btScalar angular, const std::vector<double>& armature)
    : linear_(linear), angular_(angular), armature_(armature.begin(), armature.end()) {
  const int links = int(armature.size());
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

  const btQuaternion base_to_world = world_to_body_[0].inverse();
  body.addBaseForce(quatRotate(base_to_world, -linear_ * body.getBaseMass() * vel_[0]));
  body.addBaseTorque(quatRotate(base_to_world, -angular_ * (body.getBaseInertia() * omega_[0])));
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const btVector3& w = omega_[i + 1];
    btVector3 momentum = link.m_inertiaLocal * w;  // principal axes: diagonal
    if (armature_[i] > 0 && link.m_jointType == btMultibodyLink::eRevolute) {
      const btVector3& axis = link.getAxisTop(0);  // the joint axis in the link frame
      momentum -= armature_[i] * axis.dot(w) * axis;
    }
    const btQuaternion to_world = world_to_body_[i + 1].inverse();
    body.addLinkForce(i, quatRotate(to_world, -linear_ * link.m_mass * vel_[i + 1]));
    body.addLinkTorque(i, quatRotate(to_world, -angular_ * momentum));
  }
}

}  // namespace ogmp::engine
