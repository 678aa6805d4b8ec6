#pragma once
// The choice of contact solver a scene carries (engine/contact_solver.hpp has the solvers).
#include <string>

namespace ogmp::engine {

// kBullet: Bullet's btMultiBodyConstraintSolver ("bullet", the default: committed runs trained
// with it). kShared: SharedResponseSolver ("ogmp").
enum class ContactSolverKind { kBullet, kShared };

// What SharedResponseSolver does beyond Bullet's rows; off by default (Bullet's rows).
struct SharedSolverOptions {
  // Rows only for the points that span a sole's support polygon (engine/contact_reduction.hpp).
  bool reduction = false;
  // Bullet's own PGS sweep, every row over all 6 + DOF Jacobian entries, instead of this
  // class's sweep over the entries that can be nonzero. The same bits either way
  // (engine/contact_solver_sweep.cpp); the tests compare the two.
  bool bullet_sweep = false;
  // Warm starting: a manifold point's rows start from this fraction of the impulses they
  // carried at the end of the previous solve, scaled by Bullet's articulated rule (the ratio of
  // the normal row's right-hand side to that solve's; nothing when the two differ by 2x or
  // more, the point is new or it carried no impulse), the friction pair kept inside the new normal
  // impulse's cone. Rows against a moving rigid body start from zero. 0 = off (Bullet's rows).
  // Measured and not adopted: docs/performance.md, "PGS residual, fewer iterations, warm starting".
  float warm_start = 0.0f;
};

// "bullet" | "ogmp"; anything else throws ogmp::Error naming `where` and the choices.
ContactSolverKind parse_contact_solver(const std::string& name, const std::string& where);
const char* contact_solver_name(ContactSolverKind kind);

}  // namespace ogmp::engine
