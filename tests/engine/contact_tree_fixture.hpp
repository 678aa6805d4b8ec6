#pragma once
// The hand-built contact fixture the contact-solver tests share (contact_solver_test.cpp,
// contact_solver_sweep_test.cpp): a small tree with revolute, skewed revolute, prismatic and
// fixed joints, posed off its defaults, and a scene of it standing on a plane with a ball
// dropped onto it.
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "engine/articulated_response.hpp"

namespace ogmp::engine::test {

// A floating (or pinned) base with two legs: hip (revolute, y) -> knee (revolute about a
// skewed axis, rotated frame) -> foot (prismatic, z); hip (revolute, x) -> foot (fixed).
inline std::unique_ptr<btMultiBody> make_tree(bool fixed_base) {
  auto mb = std::make_unique<btMultiBody>(5, btScalar(4.0), btVector3(0.10f, 0.12f, 0.08f),
                                          fixed_base, /*canSleep=*/false);
  const btQuaternion none(0, 0, 0, 1);
  mb->setupRevolute(0, 1.0f, btVector3(0.010f, 0.012f, 0.008f), -1, none, btVector3(0, 1, 0),
                    btVector3(0, 0.1f, -0.1f), btVector3(0, 0, -0.15f), true);
  mb->setupRevolute(1, 0.8f, btVector3(0.009f, 0.007f, 0.004f), 0,
                    btQuaternion(btVector3(1, 0, 0), 0.2f), btVector3(0.3f, 1, 0.1f).normalized(),
                    btVector3(0, 0, -0.15f), btVector3(0.01f, 0, -0.15f), true);
  mb->setupPrismatic(2, 0.5f, btVector3(0.002f, 0.003f, 0.002f), 1, none, btVector3(0, 0, 1),
                     btVector3(0, 0, -0.15f), btVector3(0.02f, 0, -0.05f), true);
  mb->setupRevolute(3, 1.0f, btVector3(0.010f, 0.011f, 0.009f), -1,
                    btQuaternion(btVector3(0, 0, 1), -0.3f), btVector3(1, 0, 0),
                    btVector3(0, -0.1f, -0.1f), btVector3(0, 0, -0.25f), true);
  mb->setupFixed(4, 0.6f, btVector3(0.002f, 0.004f, 0.003f), 3,
                 btQuaternion(btVector3(0, 1, 0), 0.1f), btVector3(0, 0, -0.25f),
                 btVector3(0.03f, 0, -0.06f), true);
  mb->finalizeMultiDof();
  mb->setLinearDamping(0);
  mb->setAngularDamping(0);
  return mb;
}

// Unequal joint positions and velocities, a tilted base.
inline void pose(btMultiBody& mb) {
  mb.setBasePos(btVector3(0.3f, -0.2f, 0.62f));
  mb.setWorldToBaseRot(btQuaternion(btVector3(0.2f, 1, 0.4f).normalized(), 0.35f));
  mb.setBaseVel(btVector3(0.1f, 0.0f, -0.2f));
  mb.setBaseOmega(btVector3(0.05f, -0.1f, 0.02f));
  const float q[4] = {0.4f, -0.7f, 0.03f, 0.25f};
  const int links[4] = {0, 1, 2, 3};
  for (int k = 0; k < 4; ++k) {
    mb.setJointPos(links[k], q[k]);
    mb.setJointVel(links[k], 0.1f * float(k + 1));
  }
}

// The posed tree after the articulated-body pass of a step (whose inertias Bullet's per-row
// response uses) and our shared response updated from it, with the pass's scratch arrays that
// Bullet's row functions take.
struct PosedTree {
  std::unique_ptr<btMultiBody> mb;
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  ArticulatedResponse shared;

  explicit PosedTree(bool fixed_base) : mb(make_tree(fixed_base)) {
    pose(*mb);
    mb->computeAccelerationsArticulatedBodyAlgorithmMultiDof(btScalar(1.0 / 120), r, v, m, false,
                                                             false, false);
    shared.update(*mb);
  }
  int dofs() const { return mb->getNumDofs() + 6; }
};

// The tree standing on a plane under PD on its joints, a ball dropped onto one foot: contacts
// multibody-plane, multibody-ball (both manifold orders occur) and ball-plane.
struct Scene {
  explicit Scene(std::unique_ptr<btMultiBodyConstraintSolver> s) : solver(std::move(s)) {
    config = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                       solver.get(), config.get());
    world->setGravity(btVector3(0, 0, -9.81f));
    world->getSolverInfo().m_splitImpulse = false;
    mb = make_tree(false);
    pose(*mb);
    mb->setBasePos(btVector3(0.3f, -0.2f, 0.55f));
    mb->setWorldToBaseRot(btQuaternion(0, 0, 0, 1));
    mb->setHasSelfCollision(false);
    world->addMultiBody(mb.get(), 2, 1 | 4);
    base_box = std::make_unique<btBoxShape>(btVector3(0.1f, 0.15f, 0.05f));
    foot_box = std::make_unique<btBoxShape>(btVector3(0.08f, 0.04f, 0.015f));
    for (int link : {-1, 2, 4}) {
      auto c = std::make_unique<btMultiBodyLinkCollider>(mb.get(), link);
      c->setCollisionShape(link < 0 ? base_box.get() : foot_box.get());
      c->setFriction(0.8f);
      btTransform tr;
      tr.setIdentity();
      tr.setOrigin(link < 0 ? mb->getBasePos() : mb->localPosToWorld(link, btVector3(0, 0, 0)));
      c->setWorldTransform(tr);
      world->addCollisionObject(c.get(), 2, 1 | 4);
      if (link < 0)
        mb->setBaseCollider(c.get());
      else
        mb->getLink(link).m_collider = c.get();
      colliders.push_back(std::move(c));
    }
    plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    ground = std::make_unique<btRigidBody>(0, nullptr, plane.get());
    ground->setFriction(1.0f);
    world->addRigidBody(ground.get(), 1, 2 | 4);
    sphere = std::make_unique<btSphereShape>(0.05f);
    btVector3 inertia;
    sphere->calculateLocalInertia(0.4f, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(0.4f, nullptr, sphere.get(), inertia);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(btVector3(0.45f, -0.45f, 0.5f));
    ball = std::make_unique<btRigidBody>(info);
    ball->setFriction(0.5f);
    world->addRigidBody(ball.get(), 4, 1 | 2);
    for (int link = 0; link < 4; ++link) hold[link] = mb->getJointPos(link);
  }
  ~Scene() {
    world->removeRigidBody(ball.get());
    world->removeRigidBody(ground.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    world->removeMultiBody(mb.get());
  }
  void step() {
    for (int link = 0; link < 4; ++link)
      mb->addJointTorque(
          link, -30.0f * (mb->getJointPos(link) - hold[link]) - 1.0f * mb->getJointVel(link));
    world->stepSimulation(btScalar(1.0 / 120), 0, btScalar(1.0 / 120));
  }
  std::vector<float> state() const {
    std::vector<float> s;
    const btVector3& p = mb->getBasePos();
    const btQuaternion& q = mb->getWorldToBaseRot();
    for (float x : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) s.push_back(x);
    for (int i = 0; i < mb->getNumDofs() + 6; ++i) s.push_back(mb->getVelocityVector()[i]);
    for (int link = 0; link < 4; ++link) s.push_back(mb->getJointPos(link));
    const btVector3& b = ball->getWorldTransform().getOrigin();
    for (float x : {b.x(), b.y(), b.z()}) s.push_back(x);
    return s;
  }
  // Every manifold point's normal and two friction impulses of the last step (Bullet writes
  // them back from the solver's rows), manifold by manifold.
  std::vector<float> impulses() const {
    std::vector<float> s;
    btDispatcher* d = world->getDispatcher();
    for (int m = 0; m < d->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
      for (int j = 0; j < manifold->getNumContacts(); ++j) {
        const btManifoldPoint& cp = manifold->getContactPoint(j);
        for (float x :
             {cp.m_appliedImpulse, cp.m_appliedImpulseLateral1, cp.m_appliedImpulseLateral2})
          s.push_back(x);
      }
    }
    return s;
  }

  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBody> mb;
  std::unique_ptr<btBoxShape> base_box, foot_box;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::unique_ptr<btStaticPlaneShape> plane;
  std::unique_ptr<btRigidBody> ground;
  std::unique_ptr<btSphereShape> sphere;
  std::unique_ptr<btRigidBody> ball;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;  // last: destroyed first
  float hold[4] = {};
};

}  // namespace ogmp::engine::test
