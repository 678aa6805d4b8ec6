#pragma once
// The response of a btMultiBody to unit impulses, from one factorisation per solver call
// instead of one articulated-body pass per constraint row.
//
// Bullet builds each contact row by walking the chain for the row's Jacobian
// (fillContactJacobianMultiDof) and running an articulated-body pass for its response
// M^-1 J^T (calcAccelerationDeltasMultiDof). Both are linear in the spatial force the row
// applies to its link, f = [(p - o) x n; n] about the base COM o. So per solver call this
// builds the joint-space inertia M once (composite rigid bodies, in double), factors it
// (M = L^T L along the tree, no fill-in), and per link that carries contacts solves M Y = S^T for
// the link's six unit spatial forces; every row on that link is then J = S^T f and M^-1 J^T = Y f,
// a few dozen multiply-adds instead of two passes over the tree.
//
// Same conventions as Bullet (generalised velocities [base omega, base COM velocity (world),
// joint rates], link frames at the COM); revolute, prismatic and fixed joints. The Jacobian
// and response agree with Bullet's to float rounding (tests/engine/contact_solver_test.cpp),
// not bit for bit.
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <array>
#include <vector>

namespace ogmp::engine {

class ArticulatedResponse {
 public:
  // Whether every joint of `mb` is one this class models (revolute, prismatic, fixed).
  static bool supports(const btMultiBody& mb);

  // Rebuilds kinematics, M and its factor from `mb`'s current state, and forgets the link
  // responses of the previous state. Allocates only when the body's size changes.
  void update(const btMultiBody& mb);
  // update(), and the joint-space inertia M it factors into `out`: (6 + dofs)^2, row-major, in
  // Bullet's generalised velocities (a fixed base's six rows and columns are the identity).
  void joint_space_inertia(const btMultiBody& mb, std::vector<double>& out);
  // Row of a unit force along `dir` (world) at `point` (world) on `link` (-1: the base):
  // `jac` (6 + dofs) as fillContactJacobianMultiDof, `delta` (6 + dofs) = M^-1 jac^T as
  // calcAccelerationDeltasMultiDof. The link's response is computed on first use after update.
  void row(int link, const btVector3& point, const btVector3& dir, btScalar* jac, btScalar* delta);

  const btMultiBody* body() const { return body_; }
  // Link responses solved since the last update (each is six solves against the factor).
  int links_solved() const { return links_solved_; }

 private:
  using Vec3 = std::array<double, 3>;
  using Motion = std::array<double, 6>;  // [angular; linear at the base COM], world
  using Mat3 = std::array<double, 9>;    // row-major
  void build(const btMultiBody& mb);     // kinematics, composite inertias and M (unfactored)
  void factor();
  void solve_link(int link);

  const btMultiBody* body_ = nullptr;
  int num_links_ = 0;
  int ndof_ = 0;  // joint dofs
  bool fixed_base_ = false;
  Vec3 origin_{};                // base COM, world: the reference point of every motion and force
  std::vector<int> parent_;      // per link
  std::vector<int> dof_offset_;  // per link
  std::vector<int> dof_count_;   // per link
  std::vector<Motion> motion_;   // per joint dof: its motion subspace, world
  std::vector<std::array<double, 36>> composite_;  // per body (0: base), 6x6 row-major
  std::vector<int> dof_parent_;      // per generalised velocity: its parent in the tree, or -1
  std::vector<double> mass_matrix_;  // (6 + ndof)^2, row-major; lower triangle: L of M = L^T L
  std::vector<double> response_;     // per link + base: (6 + ndof) x 6 row-major, Y = M^-1 S^T
  std::vector<char> solved_;         // per link + base
  std::vector<Mat3> rot_;            // scratch per body: world -> local
  std::vector<Vec3> com_;            // scratch per body: COM, world
  int links_solved_ = 0;
};

}  // namespace ogmp::engine
