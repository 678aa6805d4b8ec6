#include "engine/bullet_world.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "engine/contact_solver.hpp"
#include "engine/filtered_broadphase.hpp"
#include "engine/pd_actuator.hpp"

namespace ogmp::engine {
namespace {

// Collision filtering: the robot never collides with itself (no self-collision, cheapest), only
// with the object and the terrain. Bits above Bullet's predefined filter groups.
constexpr int kRobotGroup = 1 << 6;
constexpr int kObjectGroup = 1 << 7;
constexpr int kTerrainGroup = 1 << 8;

// A manifold point closer than this counts as touching (Bullet keeps points up to the
// contact-breaking threshold, 2 cm, apart).
constexpr btScalar kTouchDistance = btScalar(0.005);

// Small pools: Bullet's defaults (4096 manifolds and algorithms) cost megabytes per world, and
// a robot-ball-ground scene has a handful of pairs; Bullet falls back to the heap beyond them.
constexpr int kPoolSize = 64;

btVector3 to_bt(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}

btQuaternion to_bt_quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}

}  // namespace

EnvWorld::EnvWorld(const SceneSpec& scene, const SceneShapes& shapes)
    : scene_(scene),
      model_(*scene.robot),
      base_com_from_link_(to_bt(model_.urdf.bodies[0].inertial_frame).inverse()),
      dt_(btScalar(scene.physics_dt)),
      object_drag_(scene.object ? btScalar(scene.object->drag_coefficient) : btScalar(0)),
      rolling_torque_(scene.object ? btScalar(scene.object->rolling_resistance *
                                              scene.object->urdf.bodies[0].mass *
                                              scene.gravity.norm() * scene.object->radius)
                                   : btScalar(0)),
      gravity_dir_(scene.gravity.norm() > 0 ? to_bt(scene.gravity.normalized())
                                            : btVector3(0, 0, 0)) {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = kPoolSize;
  info.m_defaultMaxCollisionAlgorithmPoolSize = kPoolSize;
  info.m_useEpaPenetrationAlgorithm = true;  // the default; the Minkowski solver races (§4.2)
  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>(info);
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  // A few dozen proxies at most. The ogmp path skips the robot's self pairs before the pair
  // cache (the same pairs in the same order, engine/filtered_broadphase.hpp); Bullet's path keeps
  // Bullet's broadphase as it is.
  if (scene.contact_solver == ContactSolverKind::kShared)
    broadphase_ = std::make_unique<FilteredBroadphase>(64);
  else
    broadphase_ = std::make_unique<btSimpleBroadphase>(64);
  solver_ = make_contact_solver(scene.contact_solver, scene.shared_solver);
  world_ = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                      solver_.get(), collision_config_.get());
  world_->setGravity(to_bt(scene.gravity));
  world_->getSolverInfo().m_numIterations = scene.solver_iterations;
  // Bullet's split impulse corrects penetration for rigid bodies only; Featherstone bodies lose
  // the correction, and a joint driven into its limit (or a foot into the ground) would sink
  // for good. Plain Baumgarte (ERP) applies to both.
  world_->getSolverInfo().m_splitImpulse = false;

  foot_of_body_.assign(model_.urdf.bodies.size(), -1);
  for (size_t f = 0; f < model_.foot_bodies.size(); ++f)
    foot_of_body_[model_.foot_bodies[f]] = int(f);

  build_robot(shapes);
  if (scene.link_damping && model_.damps_links()) {
    std::vector<double> armature;  // link j carries actuated joint j
    for (const JointActuator& a : model_.actuators) armature.push_back(a.armature);
    link_damping_ = LinkDamping(btScalar(model_.link_linear_damping),
                                btScalar(model_.link_angular_damping), armature);
  }
  build_object(shapes);
  build_terrain(shapes);
}

EnvWorld::~EnvWorld() {
  // Constraints and bodies leave the world before it goes; collision objects are unlinked by
  // the world's destructor (declared last, destroyed first).
  for (auto& limit : limits_) world_->removeMultiBodyConstraint(limit.get());
  world_->removeMultiBody(robot_.get());
}

void EnvWorld::build_robot(const SceneShapes& shapes) {
  const std::vector<Body>& bodies = model_.urdf.bodies;
  const int J = model_.num_joints();
  const Body& base = bodies[0];
  robot_ = std::make_unique<btMultiBody>(J, btScalar(base.mass), to_bt(base.principal_inertia),
                                         scene_.fixed_base, /*canSleep=*/false);
  for (int j = 0; j < J; ++j) {
    const Body& child = bodies[j + 1];
    const Body& parent = bodies[child.parent];
    const UrdfJoint& joint = model_.urdf.joints[child.joint];
    // Bullet's link frames are COM principal frames; the joint frame is the child body frame.
    const Eigen::Matrix3d R_pc = parent.inertial_frame.linear();  // parent COM axes in parent
    const Eigen::Matrix3d R_cc = child.inertial_frame.linear();   // child COM axes in child
    const Eigen::Matrix3d R_pb = child.joint_origin.linear();     // child frame in parent
    const Eigen::Matrix3d rot_parent_to_this = R_cc.transpose() * R_pb.transpose() * R_pc;
    const Eigen::Vector3d axis = R_cc.transpose() * joint.axis;
    const Eigen::Vector3d parent_com_to_pivot =
        R_pc.transpose() * (child.joint_origin.translation() - parent.inertial_frame.translation());
    const Eigen::Vector3d pivot_to_com = R_cc.transpose() * child.inertial_frame.translation();
    const int parent_link = child.parent - 1;  // Bullet: -1 is the base
    if (joint.type == JointType::kPrismatic) {
      robot_->setupPrismatic(j, btScalar(child.mass), to_bt(child.principal_inertia), parent_link,
                             to_bt_quat(rot_parent_to_this), to_bt(axis),
                             to_bt(parent_com_to_pivot), to_bt(pivot_to_com),
                             /*disableParentCollision=*/true);
    } else {
      robot_->setupRevolute(j, btScalar(child.mass), to_bt(child.principal_inertia), parent_link,
                            to_bt_quat(rot_parent_to_this), to_bt(axis), to_bt(parent_com_to_pivot),
                            to_bt(pivot_to_com), /*disableParentCollision=*/true);
    }
  }
  robot_->finalizeMultiDof();
  robot_->setCanSleep(false);
  robot_->setHasSelfCollision(false);
  // No artificial damping (Bullet defaults to 0.04): the analytic tests need the bare dynamics.
  robot_->setLinearDamping(0);
  robot_->setAngularDamping(0);
  robot_->setMaxCoordinateVelocity(btScalar(scene_.max_joint_speed));
  robot_->setUseGyroTerm(true);
  world_->addMultiBody(robot_.get(), kRobotGroup, kObjectGroup | kTerrainGroup);

  for (size_t b = 0; b < bodies.size(); ++b) {
    btCollisionShape* shape = shapes.robot_body(int(b));
    const int link = int(b) - 1;
    // Bullet solves a joint-limit constraint only in the island of its link's collider (and
    // its non-split path passes the wrong constraint count), so a link that must not collide
    // still gets a collider: an empty shape in no collision group.
    const bool placeholder = shape == nullptr;
    if (placeholder && link < 0) continue;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(robot_.get(), link);
    collider->setCollisionShape(placeholder ? shapes.placeholder() : shape);
    collider->setFriction(btScalar(model_.friction));
    collider->setRestitution(0);
    collider->setUserIndex(int(b));
    collider->setUserIndex2(int(ColliderKind::kRobot));
    collider->setActivationState(DISABLE_DEACTIVATION);
    if (scene_.contact_processing_threshold)
      collider->setContactProcessingThreshold(btScalar(*scene_.contact_processing_threshold));
    if (placeholder) {
      world_->addCollisionObject(collider.get(), 0, 0);
    } else {
      world_->addCollisionObject(collider.get(), kRobotGroup, kObjectGroup | kTerrainGroup);
    }
    if (link < 0) {
      robot_->setBaseCollider(collider.get());
    } else {
      robot_->getLink(link).m_collider = collider.get();
    }
    colliders_.push_back(std::move(collider));
  }
  for (int j = 0; j < J; ++j) {
    const UrdfJoint& joint = model_.urdf.actuated(j);
    if (!joint.has_limits) continue;
    limits_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
        robot_.get(), j, btScalar(joint.lower), btScalar(joint.upper)));
    world_->addMultiBodyConstraint(limits_.back().get());
  }
  scratch_rot_.resize(J + 1);
  scratch_pos_.resize(J + 1);
}

void EnvWorld::build_object(const SceneShapes& shapes) {
  if (!scene_.object) return;
  const ObjectSpec& spec = *scene_.object;
  const Body& body = spec.urdf.bodies[0];
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(body.mass), nullptr, shapes.object(),
                                                to_bt(body.principal_inertia));
  info.m_friction = btScalar(spec.friction);
  info.m_restitution = btScalar(spec.restitution);
  object_ = std::make_unique<btRigidBody>(info);
  object_->setActivationState(DISABLE_DEACTIVATION);
  object_->setUserIndex(-1);
  object_->setUserIndex2(int(ColliderKind::kObject));
  world_->addRigidBody(object_.get(), kObjectGroup, kRobotGroup | kTerrainGroup);
}

void EnvWorld::build_terrain(const SceneShapes& shapes) {
  for (const TerrainPiece& piece : shapes.terrain()) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, piece.shape);
    info.m_startWorldTransform = piece.pose;
    info.m_friction = btScalar(scene_.terrain.friction);
    info.m_restitution = btScalar(scene_.terrain.restitution);
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(-1);
    body->setUserIndex2(int(ColliderKind::kTerrain));
    world_->addRigidBody(body.get(), kTerrainGroup, kRobotGroup | kObjectGroup);
    terrain_.push_back(std::move(body));
  }
}

void EnvWorld::substep(const float* targets, float* torque_out, uint8_t* at_limit_out) {
  const int J = model_.num_joints();
  for (int j = 0; j < J; ++j) {
    bool at_limit = false;
    const double tau = pd_torque(model_.actuators[j], targets[j], robot_->getJointPos(j),
                                 robot_->getJointVel(j), at_limit);
    robot_->addJointTorque(j, btScalar(tau));
    torque_out[j] = float(tau);
    if (at_limit_out != nullptr) at_limit_out[j] = at_limit ? 1 : 0;
  }
  if (link_damping_.active()) link_damping_.apply(*robot_);
  if (object_drag_ > 0) {  // the reference's drag: F = -c v|v| per horizontal axis
    const btVector3& v = object_->getLinearVelocity();
    object_->applyCentralForce(
        btVector3(-object_drag_ * v.x() * btFabs(v.x()), -object_drag_ * v.y() * btFabs(v.y()), 0));
  }
  if (rolling_torque_ > 0) apply_rolling_resistance();
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  world_->stepSimulation(dt_, 0, dt_);
  stepped_since_teleport_ = true;
}

bool EnvWorld::object_terrain_normal(btVector3& normal) const {
  const int n = dispatcher_->getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = dispatcher_->getInternalManifoldPointer()[m];
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool object_first = a == object_.get();
    if (!object_first && b != object_.get()) continue;
    if (ColliderKind((object_first ? b : a)->getUserIndex2()) != ColliderKind::kTerrain) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& cp = manifold->getContactPoint(p);
      if (cp.getDistance() > kTouchDistance) continue;
      // Bullet's normal is on body 1, pointing at body 0: turn it to point at the object.
      normal = object_first ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB;
      return true;
    }
  }
  return false;
}

void EnvWorld::apply_rolling_resistance() {
  btVector3 normal;
  if (!object_terrain_normal(normal)) return;
  const btVector3 w = object_->getAngularVelocity();
  const btVector3 rolling = w - normal * w.dot(normal);  // spin about the normal is not rolling
  const btScalar rate = rolling.length();
  if (!(rate > 0)) return;
  // The normal force is the object's weight on the incline; the torque never does more than
  // stop the rolling within this substep (so a ball comes to rest instead of rocking).
  const btScalar weight_share = btFabs(normal.dot(gravity_dir_));
  btVector3 torque = -(rolling_torque_ * weight_share / rate) * rolling;
  const btScalar change = (object_->getInvInertiaTensorWorld() * torque).length() * dt_;
  if (change > rate) torque *= rate / change;
  object_->applyTorque(torque);
}

SubstepContacts EnvWorld::contacts() const {
  SubstepContacts out;
  const int n = dispatcher_->getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = dispatcher_->getInternalManifoldPointer()[m];
    bool touching = false;
    for (int p = 0; p < manifold->getNumContacts() && !touching; ++p) {
      touching = manifold->getContactPoint(p).getDistance() <= kTouchDistance;
    }
    if (!touching) continue;
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    if (ColliderKind(a->getUserIndex2()) != ColliderKind::kRobot) std::swap(a, b);
    if (ColliderKind(a->getUserIndex2()) != ColliderKind::kRobot) continue;  // object-terrain
    const ColliderKind other = ColliderKind(b->getUserIndex2());
    if (other == ColliderKind::kObject) {
      out.robot_object = true;
    } else if (other == ColliderKind::kTerrain) {
      const int foot = foot_of_body_[a->getUserIndex()];
      if (foot >= 0) out.feet |= 1u << foot;
    }
  }
  return out;
}

void EnvWorld::set_state(const btTransform& base_link_pose, const btVector3& base_velocity,
                         const double* q, const btTransform& object_pose) {
  if (object_ && stepped_since_teleport_) inertia_basis_ = object_->getWorldTransform().getBasis();
  stepped_since_teleport_ = false;
  const btTransform base_link_from_com = base_com_from_link_.inverse();
  robot_->setBaseWorldTransform(base_link_pose * base_link_from_com);
  robot_->setBaseVel(base_velocity);  // the COM's; with zero omega every point's
  robot_->setBaseOmega(btVector3(0, 0, 0));
  for (int j = 0; j < model_.num_joints(); ++j) {
    robot_->setJointPos(j, btScalar(q[j]));
    robot_->setJointVel(j, 0);
  }
  robot_->clearForcesAndTorques();
  robot_->clearConstraintForces();
  robot_->updateCollisionObjectWorldTransforms(scratch_rot_, scratch_pos_);
  if (object_) {
    const btTransform object_link_from_com = to_bt(scene_.object->urdf.bodies[0].inertial_frame);
    object_->setWorldTransform(object_pose * object_link_from_com);
    object_->setInterpolationWorldTransform(object_->getWorldTransform());
    object_->setLinearVelocity(btVector3(0, 0, 0));
    object_->setAngularVelocity(btVector3(0, 0, 0));
    object_->setInterpolationLinearVelocity(btVector3(0, 0, 0));
    object_->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    object_->clearForces();
  }
  // Forget cached contacts (and their warm-start impulses): a reset world continues exactly
  // like a fresh one from the same state.
  btOverlappingPairCache* pairs = broadphase_->getOverlappingPairCache();
  for (int i = 0; i < world_->getNumCollisionObjects(); ++i) {
    btCollisionObject* o = world_->getCollisionObjectArray()[i];
    if (o->getBroadphaseHandle() != nullptr)
      pairs->cleanProxyFromPairs(o->getBroadphaseHandle(), dispatcher_.get());
  }
}

void EnvWorld::object_inertia_basis(double* out) const {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = double(inertia_basis_[r][c]);
  }
}

void EnvWorld::restore_object_inertia_basis(const double* b) {
  // btScalar -> double -> btScalar is exact.
  inertia_basis_.setValue(btScalar(b[0]), btScalar(b[1]), btScalar(b[2]), btScalar(b[3]),
                          btScalar(b[4]), btScalar(b[5]), btScalar(b[6]), btScalar(b[7]),
                          btScalar(b[8]));
  stepped_since_teleport_ = false;
  // setCenterOfMassTransform recomputes the world inertia from the basis, as a substep does.
  if (object_) object_->setCenterOfMassTransform(btTransform(inertia_basis_, btVector3(0, 0, 0)));
}

void EnvWorld::overlapping_pairs(std::vector<int32_t>& out) const {
  const btBroadphasePairArray& pairs =
      broadphase_->getOverlappingPairCache()->getOverlappingPairArray();
  out.clear();
  for (int p = 0; p < pairs.size(); ++p) {
    for (const btBroadphaseProxy* proxy : {pairs[p].m_pProxy0, pairs[p].m_pProxy1}) {
      out.push_back(
          static_cast<const btCollisionObject*>(proxy->m_clientObject)->getWorldArrayIndex());
    }
  }
}

void EnvWorld::restore_overlapping_pairs(const std::vector<int32_t>& pairs) {
  btOverlappingPairCache* cache = broadphase_->getOverlappingPairCache();
  const btCollisionObjectArray& objects = world_->getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    if (objects[i]->getBroadphaseHandle() != nullptr)
      cache->removeOverlappingPairsContainingProxy(objects[i]->getBroadphaseHandle(),
                                                   dispatcher_.get());
  }
  if (pairs.size() % 2 != 0) throw Error("overlapping pairs: an odd number of indices");
  for (size_t k = 0; k < pairs.size(); k += 2) {
    const int32_t a = pairs[k], b = pairs[k + 1];
    if (a < 0 || b < 0 || a >= objects.size() || b >= objects.size() || a == b) {
      throw Error("overlapping pairs: pair (" + std::to_string(a) + ", " + std::to_string(b) +
                  ") names no two of the world's " + std::to_string(objects.size()) +
                  " collision objects");
    }
    btBroadphaseProxy* pa = objects[a]->getBroadphaseHandle();
    btBroadphaseProxy* pb = objects[b]->getBroadphaseHandle();
    if (pa == nullptr || pb == nullptr || cache->findPair(pa, pb) != nullptr ||
        cache->addOverlappingPair(pa, pb) == nullptr) {
      throw Error("overlapping pairs: objects " + std::to_string(a) + " and " + std::to_string(b) +
                  " do not form a pair in this world");
    }
  }
}

btTransform EnvWorld::base_link_pose() const {
  return robot_->getBaseWorldTransform() * base_com_from_link_;
}

btTransform EnvWorld::body_pose(int b) const {
  if (b == 0) return base_link_pose();
  // Every link has a collider (a placeholder where it does not collide), which Bullet moves to
  // the link's COM principal frame at each step and teleport.
  const btMultiBodyLinkCollider* collider = robot_->getLink(b - 1).m_collider;
  return collider->getWorldTransform() * to_bt(model_.urdf.bodies[b].inertial_frame).inverse();
}

void EnvWorld::base_velocity(btVector3& linear, btVector3& angular) const {
  angular = robot_->getBaseOmega();
  const btTransform com = robot_->getBaseWorldTransform();
  const btVector3 com_to_link = com.getBasis() * base_com_from_link_.getOrigin();
  linear = robot_->getBaseVel() + angular.cross(com_to_link);
}

}  // namespace ogmp::engine
