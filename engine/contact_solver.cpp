#include "engine/contact_solver.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "engine/bullet_world.hpp"
#include "engine/contact_reduction.hpp"
#include "engine/world_pool.hpp"

// The row set-up below restates Bullet 3.24's btMultiBodyConstraintSolver::convertMultiBodyContact
// and setupMultiBodyContactConstraint (bullet3, src/BulletDynamics/Featherstone/) for the
// features the engine uses: same rows in the same order, same fields, same float expressions in
// the same order (this file is compiled without FMA contraction, as Debian's Bullet is), so that
// with per_row the result is Bullet's bit for bit. Only where the Jacobian and response of a
// multibody row come from differs.

namespace ogmp::engine {

ContactSolverKind parse_contact_solver(const std::string& name, const std::string& where) {
  if (name == "bullet") return ContactSolverKind::kBullet;
  if (name == "ogmp") return ContactSolverKind::kShared;
  throw Error(where + ": contact solver must be \"bullet\" or \"ogmp\", got \"" + name + "\"");
}

const char* contact_solver_name(ContactSolverKind kind) {
  return kind == ContactSolverKind::kBullet ? "bullet" : "ogmp";
}

std::unique_ptr<btMultiBodyConstraintSolver> make_contact_solver(
    ContactSolverKind kind, const SharedSolverOptions& options) {
  if (kind == ContactSolverKind::kShared)
    return std::make_unique<SharedResponseSolver>(/*per_row=*/false, options);
  return std::make_unique<btMultiBodyConstraintSolver>();
}

ArticulatedResponse* SharedResponseSolver::response_for(const btMultiBody* mb) {
  Response* entry = nullptr;
  for (auto& r : responses_)
    if (r->body == mb) entry = r.get();
  if (entry == nullptr) {
    responses_.push_back(std::make_unique<Response>());
    entry = responses_.back().get();
    entry->body = mb;
  }
  if (!ArticulatedResponse::supports(*mb)) return nullptr;
  if (!entry->fresh) {
    entry->response.update(*mb);
    entry->fresh = true;
  }
  return &entry->response;
}

void SharedResponseSolver::convertContacts(btPersistentManifold** manifolds, int num_manifolds,
                                           const btContactSolverInfo& info) {
  for (auto& r : responses_) r->fresh = false;  // positions changed since the last call
  normal_sweep_.clear();
  friction_sweep_.clear();
  runs_.clear();
  last_chain_body_ = nullptr;
  // Bullet features this class does not restate: friction-direction caching and articulated
  // warm starting (solver modes the engine does not set), rolling and spinning friction.
  const bool modes_ok = (info.m_solverMode & (SOLVER_ENABLE_FRICTION_DIRECTION_CACHING |
                                              SOLVER_USE_ARTICULATED_WARMSTARTING)) == 0 &&
                        (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0 &&
                        (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) == 0;
  for (int i = 0; i < num_manifolds; ++i) {
    btPersistentManifold* manifold = manifolds[i];
    const bool multibody = btMultiBodyLinkCollider::upcast(manifold->getBody0()) != nullptr ||
                           btMultiBodyLinkCollider::upcast(manifold->getBody1()) != nullptr;
    if (!multibody) {
      convertContact(manifold, info);
      continue;
    }
    bool plain = modes_ok;
    for (int j = 0; plain && j < manifold->getNumContacts(); ++j) {
      const btManifoldPoint& cp = manifold->getContactPoint(j);
      plain = cp.m_combinedSpinningFriction <= 0 && cp.m_combinedRollingFriction <= 0;
    }
    if (plain) {
      convert_manifold(manifold, info);
    } else {
      ++bullet_manifolds_;
      convertMultiBodyContact(manifold, info);
    }
  }
  // Joint limits and other multibody constraints: Bullet's own code, given no manifolds.
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
  // Rows of Bullet's conversion (after the last of ours) keep Bullet's resolve.
  normal_sweep_.resize(size_t(m_multiBodyNormalContactConstraints.size()));
  friction_sweep_.resize(size_t(m_multiBodyFrictionContactConstraints.size()));
  // The restated iteration has only the implicit-cone branch of Bullet's (the only mode
  // convert_manifold builds rows for, modes_ok); without one of our rows it is Bullet's anyway.
  sweep_ours_ = false;
  if (modes_ok && !options_.bullet_sweep)
    for (const SweepRow& r : normal_sweep_) sweep_ours_ = sweep_ours_ || r.ours;
}

void SharedResponseSolver::convert_manifold(btPersistentManifold* manifold,
                                            const btContactSolverInfo& info) {
  const btMultiBodyLinkCollider* fcA = btMultiBodyLinkCollider::upcast(manifold->getBody0());
  const btMultiBodyLinkCollider* fcB = btMultiBodyLinkCollider::upcast(manifold->getBody1());
  btMultiBody* mbA = fcA ? fcA->m_multiBody : nullptr;
  btMultiBody* mbB = fcB ? fcB->m_multiBody : nullptr;
  auto* colObj0 = const_cast<btCollisionObject*>(manifold->getBody0());
  auto* colObj1 = const_cast<btCollisionObject*>(manifold->getBody1());
  const int solverBodyIdA = mbA ? -1 : getOrInitSolverBody(*colObj0, info.m_timeStep);
  const int solverBodyIdB = mbB ? -1 : getOrInitSolverBody(*colObj1, info.m_timeStep);

  auto init = [&](btMultiBodySolverConstraint& row, btManifoldPoint& cp) {
    row.m_orgConstraint = nullptr;
    row.m_orgDofIndex = -1;
    row.m_solverBodyIdA = solverBodyIdA;
    row.m_solverBodyIdB = solverBodyIdB;
    row.m_multiBodyA = mbA;
    if (mbA) row.m_linkA = fcA->m_link;
    row.m_multiBodyB = mbB;
    if (mbB) row.m_linkB = fcB->m_link;
    row.m_originalContactPoint = &cp;
  };

  const int num_points = manifold->getNumContacts();
  std::uint32_t kept = ~0u;
  if (options_.reduction && num_points > 1) {
    btVector3 positions[MANIFOLD_CACHE_SIZE];
    btScalar distances[MANIFOLD_CACHE_SIZE];
    for (int j = 0; j < num_points; ++j) {
      positions[j] = manifold->getContactPoint(j).getPositionWorldOnB();
      distances[j] = manifold->getContactPoint(j).getDistance();
    }
    kept = support_points(positions, distances, num_points,
                          manifold->getContactPoint(0).m_normalWorldOnB);
  }
  for (int j = 0; j < num_points; ++j) {
    btManifoldPoint& cp = manifold->getContactPoint(j);
    if (!(cp.getDistance() <= manifold->getContactProcessingThreshold()) || !(kept & (1u << j))) {
      if (cp.getDistance() <= manifold->getContactProcessingThreshold()) ++points_reduced_;
      cp.m_appliedImpulse = 0;  // as Bullet: no warm start from a point out of reach
      cp.m_prevRHS = 0;
      continue;
    }
    ++points_solved_;
    btScalar relaxation;
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal =
        m_multiBodyNormalContactConstraints.expandNonInitializing();
    init(normal, cp);
    setup_row(normal, cp.m_normalWorldOnB, cp, info, relaxation, /*friction=*/false);
    // A row's pattern depends on its bodies and links only: the point's three rows share it.
    const SweepRow pattern = sweep_row(normal);
    normal_sweep_.resize(size_t(normal_index), SweepRow{});  // Bullet's rows before this one
    normal_sweep_.push_back(pattern);

    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();
    btPlaneSpace1(cp.m_normalWorldOnB, cp.m_lateralFrictionDir1, cp.m_lateralFrictionDir2);
    cp.m_lateralFrictionDir1.normalize();
    cp.m_lateralFrictionDir2.normalize();
    for (btVector3* dir : {&cp.m_lateralFrictionDir1, &cp.m_lateralFrictionDir2}) {
      applyAnisotropicFriction(colObj0, *dir, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      applyAnisotropicFriction(colObj1, *dir, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      friction_sweep_.resize(size_t(m_multiBodyFrictionContactConstraints.size()), SweepRow{});
      friction_sweep_.push_back(pattern);
      btMultiBodySolverConstraint& row =
          m_multiBodyFrictionContactConstraints.expandNonInitializing();
      init(row, cp);
      row.m_frictionIndex = normal_index;
      setup_row(row, *dir, cp, info, relaxation, /*friction=*/true);
    }
    if (options_.warm_start > 0) warm_start_point(normal_index, cp);
    if (info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION)
      cp.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
  }
}

void SharedResponseSolver::fill_multibody(btMultiBody* mb, int link, const btVector3& point,
                                          const btVector3& dir, int& velocity_index,
                                          int& jacobian_index) {
  const int ndof = mb->getNumDofs() + 6;
  velocity_index = mb->getCompanionId();
  if (velocity_index < 0) {
    velocity_index = m_data.m_deltaVelocities.size();
    mb->setCompanionId(velocity_index);
    m_data.m_deltaVelocities.resize(m_data.m_deltaVelocities.size() + ndof);
  }
  jacobian_index = m_data.m_jacobians.size();
  m_data.m_jacobians.resize(m_data.m_jacobians.size() + ndof);
  m_data.m_deltaVelocitiesUnitImpulse.resize(m_data.m_deltaVelocitiesUnitImpulse.size() + ndof);
  btScalar* jac = &m_data.m_jacobians[jacobian_index];
  btScalar* delta = &m_data.m_deltaVelocitiesUnitImpulse[jacobian_index];
  ArticulatedResponse* response = per_row_ ? nullptr : response_for(mb);
  if (response != nullptr) {
    response->row(link, point, dir, jac, delta);
    ++shared_rows_;
  } else {
    mb->fillContactJacobianMultiDof(link, point, dir, jac, m_data.scratch_r, m_data.scratch_v,
                                    m_data.scratch_m);
    mb->calcAccelerationDeltasMultiDof(jac, delta, m_data.scratch_r, m_data.scratch_v);
  }
}

void SharedResponseSolver::setup_row(btMultiBodySolverConstraint& c, const btVector3& normal,
                                     btManifoldPoint& cp, const btContactSolverInfo& info,
                                     btScalar& relaxation, bool friction) {
  btMultiBody* mbA = c.m_multiBodyA;
  btMultiBody* mbB = c.m_multiBodyB;
  const btVector3& pos1 = cp.getPositionWorldOnA();
  const btVector3& pos2 = cp.getPositionWorldOnB();
  btSolverBody* bodyA = mbA ? nullptr : &m_tmpSolverBodyPool[c.m_solverBodyIdA];
  btSolverBody* bodyB = mbB ? nullptr : &m_tmpSolverBodyPool[c.m_solverBodyIdB];
  btRigidBody* rb0 = mbA ? nullptr : bodyA->m_originalBody;
  btRigidBody* rb1 = mbB ? nullptr : bodyB->m_originalBody;
  btVector3 rel_pos1(0, 0, 0);
  btVector3 rel_pos2(0, 0, 0);
  if (bodyA) rel_pos1 = pos1 - bodyA->getWorldTransform().getOrigin();
  if (bodyB) rel_pos2 = pos2 - bodyB->getWorldTransform().getOrigin();

  relaxation = info.m_sor;
  const btScalar invTimeStep = btScalar(1) / info.m_timeStep;
  btScalar cfm;
  btScalar erp;
  if (friction) {
    cfm = info.m_frictionCFM;
    erp = info.m_frictionERP;
  } else {
    cfm = info.m_globalCfm;
    erp = info.m_erp2;
    if ((cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) ||
        (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = cp.m_contactCFM;
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = cp.m_contactERP;
    } else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      btScalar denom =
          (info.m_timeStep * cp.m_combinedContactStiffness1 + cp.m_combinedContactDamping1);
      if (denom < SIMD_EPSILON) denom = SIMD_EPSILON;
      cfm = btScalar(1) / denom;
      erp = (info.m_timeStep * cp.m_combinedContactStiffness1) / denom;
    }
  }
  cfm *= invTimeStep;

  if (mbA) {
    rel_pos1 = pos1 - (c.m_linkA < 0 ? mbA->getBasePos()
                                     : mbA->getLink(c.m_linkA).m_cachedWorldTransform.getOrigin());
    fill_multibody(mbA, c.m_linkA, pos1, normal, c.m_deltaVelAindex, c.m_jacAindex);
    c.m_relpos1CrossNormal = rel_pos1.cross(normal);
    c.m_contactNormal1 = normal;
  } else {
    const btVector3 torqueAxis0 = rel_pos1.cross(normal);
    c.m_relpos1CrossNormal = torqueAxis0;
    c.m_contactNormal1 = normal;
    c.m_angularComponentA =
        rb0 ? rb0->getInvInertiaTensorWorld() * torqueAxis0 * rb0->getAngularFactor()
            : btVector3(0, 0, 0);
  }
  if (mbB) {
    rel_pos2 = pos2 - (c.m_linkB < 0 ? mbB->getBasePos()
                                     : mbB->getLink(c.m_linkB).m_cachedWorldTransform.getOrigin());
    fill_multibody(mbB, c.m_linkB, pos2, -normal, c.m_deltaVelBindex, c.m_jacBindex);
    const btVector3 torqueAxis1 = rel_pos2.cross(normal);
    c.m_relpos2CrossNormal = -torqueAxis1;
    c.m_contactNormal2 = -normal;
  } else {
    const btVector3 torqueAxis1 = rel_pos2.cross(normal);
    c.m_relpos2CrossNormal = -torqueAxis1;
    c.m_contactNormal2 = -normal;
    c.m_angularComponentB =
        rb1 ? rb1->getInvInertiaTensorWorld() * -torqueAxis1 * rb1->getAngularFactor()
            : btVector3(0, 0, 0);
  }

  const int ndofA = mbA ? mbA->getNumDofs() + 6 : 0;
  const int ndofB = mbB ? mbB->getNumDofs() + 6 : 0;
  {
    btScalar denom0 = 0.f;
    btScalar denom1 = 0.f;
    if (mbA) {
      const btScalar* jacA = &m_data.m_jacobians[c.m_jacAindex];
      const btScalar* lambdaA = &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex];
      for (int i = 0; i < ndofA; ++i) denom0 += jacA[i] * lambdaA[i];
    } else if (rb0) {
      const btVector3 vec = (c.m_angularComponentA).cross(rel_pos1);
      denom0 = rb0->getInvMass() + normal.dot(vec);
    }
    if (mbB) {
      const btScalar* jacB = &m_data.m_jacobians[c.m_jacBindex];
      const btScalar* lambdaB = &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacBindex];
      for (int i = 0; i < ndofB; ++i) denom1 += jacB[i] * lambdaB[i];
    } else if (rb1) {
      const btVector3 vec = (-c.m_angularComponentB).cross(rel_pos2);
      denom1 = rb1->getInvMass() + normal.dot(vec);
    }
    const btScalar d = denom0 + denom1 + cfm;
    // A singular (redundant) row is switched off, as Bullet does.
    c.m_jacDiagABInv = d > SIMD_EPSILON ? relaxation / (d) : 0.f;
  }

  btScalar restitution = 0.f;
  btScalar distance = 0;
  if (!friction) {
    distance = cp.getDistance() + info.m_linearSlop;
  } else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR) {
    distance = (cp.getPositionWorldOnA() - cp.getPositionWorldOnB()).dot(normal);
  }

  btScalar rel_vel = 0.f;
  if (mbA) {
    const btScalar* jacA = &m_data.m_jacobians[c.m_jacAindex];
    for (int i = 0; i < ndofA; ++i) rel_vel += mbA->getVelocityVector()[i] * jacA[i];
  } else if (rb0) {
    rel_vel += (rb0->getVelocityInLocalPoint(rel_pos1) +
                (rb0->getTotalTorque() * rb0->getInvInertiaTensorWorld() * info.m_timeStep)
                    .cross(rel_pos1) +
                rb0->getTotalForce() * rb0->getInvMass() * info.m_timeStep)
                   .dot(c.m_contactNormal1);
  }
  if (mbB) {
    const btScalar* jacB = &m_data.m_jacobians[c.m_jacBindex];
    for (int i = 0; i < ndofB; ++i) rel_vel += mbB->getVelocityVector()[i] * jacB[i];
  } else if (rb1) {
    rel_vel += (rb1->getVelocityInLocalPoint(rel_pos2) +
                (rb1->getTotalTorque() * rb1->getInvInertiaTensorWorld() * info.m_timeStep)
                    .cross(rel_pos2) +
                rb1->getTotalForce() * rb1->getInvMass() * info.m_timeStep)
                   .dot(c.m_contactNormal2);
  }
  c.m_friction = cp.m_combinedFriction;
  if (!friction) {
    restitution =
        restitutionCurve(rel_vel, cp.m_combinedRestitution, info.m_restitutionVelocityThreshold);
    if (restitution <= btScalar(0.)) restitution = 0.f;
  }

  btScalar positionalError = 0.f;
  btScalar velocityError = restitution - rel_vel;
  if (friction) {
    positionalError = -distance * erp / info.m_timeStep;
  } else if (distance > 0) {
    positionalError = 0;
    velocityError -= distance / info.m_timeStep;
  } else {
    positionalError = -distance * erp / info.m_timeStep;
  }
  const btScalar penetrationImpulse = positionalError * c.m_jacDiagABInv;
  const btScalar velocityImpulse = velocityError * c.m_jacDiagABInv;
  c.m_rhs = penetrationImpulse + velocityImpulse;
  c.m_rhsPenetration = 0.f;
  if (!friction) {
    c.m_lowerLimit = 0;
    c.m_upperLimit = 1e10f;
  } else {
    c.m_lowerLimit = -c.m_friction;
    c.m_upperLimit = c.m_friction;
  }
  c.m_cfm = cfm * c.m_jacDiagABInv;
  c.m_appliedImpulse = 0.f;
  c.m_appliedPushImpulse = 0.f;
}

void SharedResponseSolver::warm_start_point(int normal_index, const btManifoldPoint& cp) {
  btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints[normal_index];
  // A moving rigid body's side would need its solver body's impulse too: not warm started.
  for (const int body : {normal.m_solverBodyIdA, normal.m_solverBodyIdB})
    if (body >= 0 && m_tmpSolverBodyPool[body].m_originalBody != nullptr) return;
  // cp holds the impulses and right-hand side Bullet wrote back after the previous solve
  // (btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish); a new point has zeros.
  // Bullet's articulated rule for the normal row: scale by the ratio of the right-hand sides,
  // none when they differ by 2x or more.
  const btScalar prev = cp.m_prevRHS;
  if (!(std::fabs(prev) > btScalar(1e-5) && prev < 2 * normal.m_rhs && normal.m_rhs < 2 * prev))
    return;
  if (!(cp.m_appliedImpulse > 0)) return;
  const btScalar scale = normal.m_rhs / prev * options_.warm_start;
  const btScalar n = cp.m_appliedImpulse * scale;
  if (!(n > 0)) return;
  // The two friction rows follow the point's directions, which btPlaneSpace1 derives from the
  // normal alone: scaled as the normal, then kept inside the cone of the new normal impulse.
  btMultiBodySolverConstraint* friction[2] = {
      &m_multiBodyFrictionContactConstraints[normal.m_frictionIndex],
      &m_multiBodyFrictionContactConstraints[normal.m_frictionIndex + 1]};
  btScalar f[2] = {cp.m_appliedImpulseLateral1 * scale, cp.m_appliedImpulseLateral2 * scale};
  const btScalar radius = friction[0]->m_friction * n;
  const btScalar length = std::sqrt(f[0] * f[0] + f[1] * f[1]);
  if (length > radius) {
    f[0] *= radius / length;
    f[1] *= radius / length;
  }
  auto start = [this](btMultiBodySolverConstraint& row, btScalar impulse) {
    row.m_appliedImpulse = impulse;
    if (row.m_multiBodyA)
      apply_side(row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex, impulse);
    if (row.m_multiBodyB)
      apply_side(row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex, impulse);
  };
  start(normal, n);
  start(*friction[0], f[0]);
  start(*friction[1], f[1]);
  ++warm_started_points_;
}

btScalar SharedResponseSolver::solveGroupCacheFriendlyIterations(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug) {
  const btScalar out = btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug);
  if (m_multiBodyNormalContactConstraints.size() > 0) {
    const double r = std::sqrt(double(m_leastSquaresResidual));
    residual_sum_ += r;
    residual_max_ = std::max(residual_max_, r);
    ++solves_;
  }
  return out;
}

SharedSolverCounters shared_solver_counters(const WorldPool& pool) {
  SharedSolverCounters c;
  for (int i = 0; i < pool.num_envs(); ++i) {
    const auto* solver =
        dynamic_cast<const SharedResponseSolver*>(&pool.env_world(i).contact_solver());
    if (solver == nullptr) continue;
    c.solves += solver->solves();
    c.points_solved += solver->points_solved();
    c.points_reduced += solver->points_reduced();
    c.warm_started += solver->warm_started_points();
    c.residual_sum += solver->residual_sum();
    c.residual_max = std::max(c.residual_max, solver->residual_max());
  }
  return c;
}

}  // namespace ogmp::engine
