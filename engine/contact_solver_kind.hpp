#pragma once
// The choice of contact solver a scene carries (engine/contact_solver.hpp has the solvers).
#include <string>

namespace ogmp::engine {

// kBullet: Bullet's btMultiBodyConstraintSolver ("bullet", the default: committed runs trained
// with it). kShared: SharedResponseSolver ("ogmp").
enum class ContactSolverKind { kBullet, kShared };

// "bullet" | "ogmp"; anything else throws ogmp::Error naming `where` and the choices.
ContactSolverKind parse_contact_solver(const std::string& name, const std::string& where);
const char* contact_solver_name(ContactSolverKind kind);

}  // namespace ogmp::engine
