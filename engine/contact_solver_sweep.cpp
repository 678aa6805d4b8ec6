// SharedResponseSolver's PGS iteration: Bullet 3.24's btMultiBodyConstraintSolver::
// solveSingleIteration, resolveSingleConstraintRowGeneric and resolveConeFrictionConstraintRows
// (bullet3, src/BulletDynamics/Featherstone/btMultiBodyConstraintSolver.cpp) restated for the
// contact rows convert_manifold builds, with one change: J . dv of a multibody side sums only
// the entries where the row's Jacobian can be nonzero.
//
// Why the bits stay Bullet's. A contact row on link l has Jacobian entries only on the base's
// six generalised velocities and the dofs of l and its ancestors; both ArticulatedResponse::row
// and Bullet's fillContactJacobianMultiDof write an exact +0 everywhere else. Bullet sums
// s += jac[i] * dv[i] in ascending i from s = +0, in float, without FMA (Debian's library is
// built for baseline x86-64; this file is compiled with -ffp-contract=off, and Bullet's inline
// helpers it calls must not come from a file contracted with FMA: tools/sanitizer_build.sh).
// A skipped term is +0 * dv[i] = +0 or -0 (dv[i] finite), and adding a zero to s changes s only
// when s is -0 and the zero is +0. s is never -0: it starts at +0, +0 + (+-0) = +0, a nonzero s
// plus a zero is s, and two nonzero floats sum to an exact zero only as +0 under round-to-nearest
// (an addition whose result is subnormal is exact, so it never rounds to zero either). So the sum
// over the nonzero pattern, in the same ascending order, is Bullet's sum bit for bit; only a
// velocity change that is already inf or NaN outside the pattern (0 * inf) would differ.
// The other side of a ground row is Bullet's fixed solver body (static objects share it; it has
// no original body): its velocity change starts at +0 and every impulse adds 0 * impulse to it,
// so it stays +0 and Bullet's deltaVelBDotn = +0 + (n . 0 + r . 0) = +0 exactly; that is the
// value used here without reading it, and applying an impulse to it is a no-op in Bullet
// (btSolverBody::internalApplyImpulse). Rows against a moving rigid body (the ball), and every
// row Bullet's own conversion built, go through Bullet's functions unchanged.
//
// The velocity write dv += impulse * M^-1 J^T stays dense: M^-1 couples every dof of a floating
// base, so the response has no structural zeros to skip.
#include <BulletDynamics/ConstraintSolver/btSolverBody.h>

#include <algorithm>
#include <cmath>

#include "engine/contact_solver.hpp"

namespace ogmp::engine {

void append_contact_jacobian_runs(const btMultiBody& mb, int link, std::vector<DofRun>& runs) {
  // From the link up: Bullet numbers a parent's dofs before its children's, so the runs come
  // out descending; they are put in ascending order, as Bullet's loop visits them.
  const size_t first = runs.size();
  for (int j = link; j >= 0; j = mb.getLink(j).m_parent) {
    const btMultibodyLink& l = mb.getLink(j);
    if (l.m_dofCount > 0) runs.push_back({6 + l.m_dofOffset, 6 + l.m_dofOffset + l.m_dofCount});
  }
  runs.push_back({0, 6});
  std::sort(runs.begin() + std::ptrdiff_t(first), runs.end(),
            [](const DofRun& a, const DofRun& b) { return a.begin < b.begin; });
  size_t kept = first;
  for (size_t i = first; i < runs.size(); ++i) {
    if (kept > first && runs[kept - 1].end == runs[i].begin)
      runs[kept - 1].end = runs[i].end;
    else
      runs[kept++] = runs[i];
  }
  runs.resize(kept);
}

void SharedResponseSolver::chain_runs(const btMultiBody& mb, int link, int& first, int& count) {
  if (&mb != last_chain_body_ || link != last_chain_link_) {
    last_chain_body_ = &mb;
    last_chain_link_ = link;
    last_chain_first_ = int(runs_.size());
    append_contact_jacobian_runs(mb, link, runs_);
    last_chain_count_ = int(runs_.size()) - last_chain_first_;
  }
  first = last_chain_first_;
  count = last_chain_count_;
}

SharedResponseSolver::SweepRow SharedResponseSolver::sweep_row(
    const btMultiBodySolverConstraint& row) {
  SweepRow s;
  s.ours = true;
  const btMultiBody* mb[2] = {row.m_multiBodyA, row.m_multiBodyB};
  const int link[2] = {mb[0] ? row.m_linkA : 0, mb[1] ? row.m_linkB : 0};
  const int body[2] = {row.m_solverBodyIdA, row.m_solverBodyIdB};
  for (int k = 0; k < 2; ++k) {
    if (mb[k] != nullptr)
      chain_runs(*mb[k], link[k], s.first[k], s.count[k]);
    else if (body[k] >= 0 && m_tmpSolverBodyPool[body[k]].m_originalBody != nullptr)
      s.ours = false;  // a moving rigid body: Bullet's resolve
  }
  return s;
}

btScalar SharedResponseSolver::side_dot(const SweepRow& row, int side, int jac_index,
                                        int velocity_index) const {
  const btScalar* jac = &m_data.m_jacobians[jac_index];
  const btScalar* dv = &m_data.m_deltaVelocities[velocity_index];
  btScalar s = 0;
  const DofRun* runs = runs_.data() + row.first[side];
  for (int r = 0; r < row.count[side]; ++r)
    for (int i = runs[r].begin; i < runs[r].end; ++i) s += jac[i] * dv[i];
  return s;
}

void SharedResponseSolver::apply_side(btMultiBody* mb, int jac_index, int velocity_index,
                                      btScalar impulse) {
  const int ndof = mb->getNumDofs() + 6;
  const btScalar* delta = &m_data.m_deltaVelocitiesUnitImpulse[jac_index];
  btScalar* dv = &m_data.m_deltaVelocities[velocity_index];
  for (int i = 0; i < ndof; ++i) dv[i] += delta[i] * impulse;  // Bullet's applyDeltaVee
  // DIRECTLY_UPDATE_VELOCITY_DURING_SOLVER_ITERATIONS, defined by Bullet's header.
  mb->applyDeltaVeeMultiDof2(delta, impulse);
}

btScalar SharedResponseSolver::resolve_row(const btMultiBodySolverConstraint& c,
                                           const SweepRow& p) {
  btScalar deltaImpulse = c.m_rhs - btScalar(c.m_appliedImpulse) * c.m_cfm;
  btScalar deltaVelADotn = 0;  // stays +0 for the fixed solver body
  btScalar deltaVelBDotn = 0;
  if (c.m_multiBodyA) deltaVelADotn = side_dot(p, 0, c.m_jacAindex, c.m_deltaVelAindex);
  if (c.m_multiBodyB) deltaVelBDotn = side_dot(p, 1, c.m_jacBindex, c.m_deltaVelBindex);
  deltaImpulse -= deltaVelADotn * c.m_jacDiagABInv;
  deltaImpulse -= deltaVelBDotn * c.m_jacDiagABInv;
  const btScalar sum = btScalar(c.m_appliedImpulse) + deltaImpulse;
  if (sum < c.m_lowerLimit) {
    deltaImpulse = c.m_lowerLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_lowerLimit;
  } else if (sum > c.m_upperLimit) {
    deltaImpulse = c.m_upperLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_upperLimit;
  } else {
    c.m_appliedImpulse = sum;
  }
  if (c.m_multiBodyA) apply_side(c.m_multiBodyA, c.m_jacAindex, c.m_deltaVelAindex, deltaImpulse);
  if (c.m_multiBodyB) apply_side(c.m_multiBodyB, c.m_jacBindex, c.m_deltaVelBindex, deltaImpulse);
  return deltaImpulse / c.m_jacDiagABInv;
}

btScalar SharedResponseSolver::resolve_cone(const btMultiBodySolverConstraint& cA,
                                            const SweepRow& pA,
                                            const btMultiBodySolverConstraint& cB,
                                            const SweepRow& pB) {
  // Each row's unclamped impulse, B's first as in Bullet (independent of each other).
  auto unclamped = [&](const btMultiBodySolverConstraint& c, const SweepRow& p,
                       btScalar& deltaImpulse) {
    deltaImpulse = c.m_rhs - btScalar(c.m_appliedImpulse) * c.m_cfm;
    btScalar deltaVelADotn = 0;
    btScalar deltaVelBDotn = 0;
    if (c.m_multiBodyA) deltaVelADotn = side_dot(p, 0, c.m_jacAindex, c.m_deltaVelAindex);
    if (c.m_multiBodyB) deltaVelBDotn = side_dot(p, 1, c.m_jacBindex, c.m_deltaVelBindex);
    deltaImpulse -= deltaVelADotn * c.m_jacDiagABInv;
    deltaImpulse -= deltaVelBDotn * c.m_jacDiagABInv;
    return btScalar(c.m_appliedImpulse) + deltaImpulse;
  };
  btScalar deltaImpulseB = 0.f;
  const btScalar sumB = unclamped(cB, pB, deltaImpulseB);
  btScalar deltaImpulseA = 0.f;
  const btScalar sumA = unclamped(cA, pA, deltaImpulseA);

  if (sumA * sumA + sumB * sumB >= cA.m_lowerLimit * cB.m_lowerLimit) {
    const btScalar angle = btAtan2(sumA, sumB);
    // Bullet writes btSin(angle) and btCos(angle); Debian's library, built by GCC, calls
    // sincosf for the pair (objdump), so this does too, whatever this build's optimisation.
    btScalar sin_angle = 0, cos_angle = 0;
    ::sincosf(angle, &sin_angle, &cos_angle);
    const btScalar sumAclipped = btFabs(cA.m_lowerLimit * sin_angle);
    const btScalar sumBclipped = btFabs(cB.m_lowerLimit * cos_angle);
    if (sumA < -sumAclipped) {
      deltaImpulseA = -sumAclipped - cA.m_appliedImpulse;
      cA.m_appliedImpulse = -sumAclipped;
    } else if (sumA > sumAclipped) {
      deltaImpulseA = sumAclipped - cA.m_appliedImpulse;
      cA.m_appliedImpulse = sumAclipped;
    } else {
      cA.m_appliedImpulse = sumA;
    }
    if (sumB < -sumBclipped) {
      deltaImpulseB = -sumBclipped - cB.m_appliedImpulse;
      cB.m_appliedImpulse = -sumBclipped;
    } else if (sumB > sumBclipped) {
      deltaImpulseB = sumBclipped - cB.m_appliedImpulse;
      cB.m_appliedImpulse = sumBclipped;
    } else {
      cB.m_appliedImpulse = sumB;
    }
  } else {
    cA.m_appliedImpulse = sumA;
    cB.m_appliedImpulse = sumB;
  }

  if (cA.m_multiBodyA)
    apply_side(cA.m_multiBodyA, cA.m_jacAindex, cA.m_deltaVelAindex, deltaImpulseA);
  if (cA.m_multiBodyB)
    apply_side(cA.m_multiBodyB, cA.m_jacBindex, cA.m_deltaVelBindex, deltaImpulseA);
  if (cB.m_multiBodyA)
    apply_side(cB.m_multiBodyA, cB.m_jacAindex, cB.m_deltaVelAindex, deltaImpulseB);
  if (cB.m_multiBodyB)
    apply_side(cB.m_multiBodyB, cB.m_jacBindex, cB.m_deltaVelBindex, deltaImpulseB);
  return deltaImpulseA / cA.m_jacDiagABInv + deltaImpulseB / cB.m_jacDiagABInv;
}

namespace {

void pos_not_updated(const btMultiBodySolverConstraint& c) {
  if (c.m_multiBodyA) c.m_multiBodyA->setPosUpdated(false);
  if (c.m_multiBodyB) c.m_multiBodyB->setPosUpdated(false);
}

}  // namespace

btScalar SharedResponseSolver::solveSingleIteration(
    int iteration, btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
    int num_manifolds, btTypedConstraint** constraints, int num_constraints,
    const btContactSolverInfo& info, btIDebugDraw* debug) {
  const bool implicit_cone = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0 &&
                             (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) == 0;
  if (!sweep_ours_ || !implicit_cone ||
      normal_sweep_.size() != size_t(m_multiBodyNormalContactConstraints.size()) ||
      friction_sweep_.size() != size_t(m_multiBodyFrictionContactConstraints.size()))
    return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, num_bodies,
                                                             manifolds, num_manifolds, constraints,
                                                             num_constraints, info, debug);

  // Rigid-body rows: Bullet's.
  btScalar leastSquaredResidual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
      debug);

  // Joint limits and other non-contact multibody rows: Bullet's loop and resolve.
  btScalar nonContactResidual = 0;
  for (int i = 0; i < info.m_numNonContactInnerIterations; ++i) {
    nonContactResidual = 0;
    for (int j = 0; j < m_multiBodyNonContactConstraints.size(); j++) {
      const int index = iteration & 1 ? j : m_multiBodyNonContactConstraints.size() - 1 - j;
      btMultiBodySolverConstraint& constraint = m_multiBodyNonContactConstraints[index];
      const btScalar residual = resolveSingleConstraintRowGeneric(constraint);
      nonContactResidual = btMax(nonContactResidual, residual * residual);
      pos_not_updated(constraint);
    }
  }
  leastSquaredResidual = btMax(leastSquaredResidual, nonContactResidual);

  // Normal rows.
  for (int j0 = 0; j0 < m_multiBodyNormalContactConstraints.size(); j0++) {
    btMultiBodySolverConstraint& constraint = m_multiBodyNormalContactConstraints[j0];
    btScalar residual = 0.f;
    if (iteration < info.m_numIterations) {
      const SweepRow& p = normal_sweep_[size_t(j0)];
      if (p.ours) {
        residual = resolve_row(constraint, p);
        ++swept_rows_;
      } else {
        residual = resolveSingleConstraintRowGeneric(constraint);
      }
    }
    leastSquaredResidual = btMax(leastSquaredResidual, residual * residual);
    pos_not_updated(constraint);
  }

  // Spinning and torsional friction rows come only from Bullet's conversion: Bullet's loops.
  for (int j1 = 0; j1 < m_multiBodySpinningFrictionContactConstraints.size(); j1++) {
    if (iteration < info.m_numIterations) {
      btMultiBodySolverConstraint& frictionConstraint =
          m_multiBodySpinningFrictionContactConstraints[j1];
      const btScalar totalImpulse =
          m_multiBodyNormalContactConstraints[frictionConstraint.m_frictionIndex].m_appliedImpulse;
      if (totalImpulse > btScalar(0)) {
        frictionConstraint.m_lowerLimit = -(frictionConstraint.m_friction * totalImpulse);
        frictionConstraint.m_upperLimit = frictionConstraint.m_friction * totalImpulse;
        const btScalar residual = resolveSingleConstraintRowGeneric(frictionConstraint);
        leastSquaredResidual = btMax(leastSquaredResidual, residual * residual);
        pos_not_updated(frictionConstraint);
      }
    }
  }
  for (int j1 = 0; j1 < m_multiBodyTorsionalFrictionContactConstraints.size(); j1++) {
    if (iteration < info.m_numIterations) {
      btMultiBodySolverConstraint& frictionConstraint =
          m_multiBodyTorsionalFrictionContactConstraints[j1];
      const btScalar totalImpulse =
          m_multiBodyNormalContactConstraints[frictionConstraint.m_frictionIndex].m_appliedImpulse;
      j1++;
      btMultiBodySolverConstraint& frictionConstraintB =
          m_multiBodyTorsionalFrictionContactConstraints[j1];
      if (totalImpulse > btScalar(0) &&
          frictionConstraint.m_frictionIndex == frictionConstraintB.m_frictionIndex) {
        frictionConstraint.m_lowerLimit = -(frictionConstraint.m_friction * totalImpulse);
        frictionConstraint.m_upperLimit = frictionConstraint.m_friction * totalImpulse;
        frictionConstraintB.m_lowerLimit = -(frictionConstraintB.m_friction * totalImpulse);
        frictionConstraintB.m_upperLimit = frictionConstraintB.m_friction * totalImpulse;
        const btScalar residual =
            resolveConeFrictionConstraintRows(frictionConstraint, frictionConstraintB);
        leastSquaredResidual = btMax(leastSquaredResidual, residual * residual);
        pos_not_updated(frictionConstraint);
        pos_not_updated(frictionConstraintB);
      }
    }
  }

  // Friction rows, in pairs clamped against the implicit cone.
  for (int j1 = 0; j1 < m_multiBodyFrictionContactConstraints.size(); j1++) {
    if (iteration < info.m_numIterations) {
      const int index = j1;
      btMultiBodySolverConstraint& frictionConstraint =
          m_multiBodyFrictionContactConstraints[index];
      const btScalar totalImpulse =
          m_multiBodyNormalContactConstraints[frictionConstraint.m_frictionIndex].m_appliedImpulse;
      j1++;
      btMultiBodySolverConstraint& frictionConstraintB = m_multiBodyFrictionContactConstraints[j1];
      if (frictionConstraint.m_frictionIndex == frictionConstraintB.m_frictionIndex) {
        frictionConstraint.m_lowerLimit = -(frictionConstraint.m_friction * totalImpulse);
        frictionConstraint.m_upperLimit = frictionConstraint.m_friction * totalImpulse;
        frictionConstraintB.m_lowerLimit = -(frictionConstraintB.m_friction * totalImpulse);
        frictionConstraintB.m_upperLimit = frictionConstraintB.m_friction * totalImpulse;
        const SweepRow& pA = friction_sweep_[size_t(index)];
        const SweepRow& pB = friction_sweep_[size_t(j1)];
        btScalar residual = 0;
        if (pA.ours && pB.ours) {
          residual = resolve_cone(frictionConstraint, pA, frictionConstraintB, pB);
          swept_rows_ += 2;
        } else {
          residual = resolveConeFrictionConstraintRows(frictionConstraint, frictionConstraintB);
        }
        leastSquaredResidual = btMax(leastSquaredResidual, residual * residual);
        pos_not_updated(frictionConstraintB);
        pos_not_updated(frictionConstraint);
      }
    }
  }
  return leastSquaredResidual;
}

}  // namespace ogmp::engine
