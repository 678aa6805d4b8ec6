#pragma once
// Which constraint solver a world's contacts go through (`env.contact_solver`), and ours.
//
// "bullet": Bullet's btMultiBodyConstraintSolver as it is: every contact row (a normal and two
// friction directions per manifold point) walks the chain for its Jacobian and runs one
// articulated-body pass for its response, which is most of a standing humanoid's substep
// (docs/performance.md).
//
// "ogmp": SharedResponseSolver, a subclass that builds the same rows (same order, same limits,
// same right-hand sides, same PGS iterations after) but takes each row's Jacobian and response
// from ArticulatedResponse: one factorised joint-space inertia per multibody and solver call,
// six solves per link in contact, a few dozen multiply-adds per row. Mathematically the same
// rows; numerically they differ from Bullet's in the last float bits, so trajectories differ
// and a run keeps the solver it trained with. With SharedSolverOptions::reduction it gives rows
// only to the manifold points that span a sole's support polygon (engine/contact_reduction.hpp).
// Its PGS iterations are Bullet's, restated so that each contact row it built reads and sums only
// the Jacobian entries of the base and the contact link's chain (engine/contact_solver_sweep.cpp):
// the same arithmetic on the same nonzero entries in the same order, so the same bits as
// Bullet's sweep over all 6 + DOF entries.
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/articulated_response.hpp"
#include "engine/contact_solver_kind.hpp"

namespace ogmp::engine {

class WorldPool;

std::unique_ptr<btMultiBodyConstraintSolver> make_contact_solver(
    ContactSolverKind kind, const SharedSolverOptions& options = {});

// Generalised velocities [begin, end) of a btMultiBody (6 base + dofs, Bullet's order).
struct DofRun {
  int begin = 0, end = 0;
};
// Where the Jacobian of a contact row on `link` (-1: the base) can be nonzero: the base's six
// and the dofs of the link and its ancestors, as ascending runs, adjacent ones merged; appended
// to `runs`. Bullet's fillContactJacobianMultiDof and ArticulatedResponse::row write +0 to every
// other entry.
void append_contact_jacobian_runs(const btMultiBody& mb, int link, std::vector<DofRun>& runs);

class SharedResponseSolver : public btMultiBodyConstraintSolver {
 public:
  // per_row = true takes every row from Bullet's own per-row passes instead, i.e. does exactly
  // what btMultiBodyConstraintSolver does through this class's code: the tests use it to check
  // that the rows are built as Bullet builds them.
  explicit SharedResponseSolver(bool per_row = false, const SharedSolverOptions& options = {})
      : per_row_(per_row), options_(options) {}

  // Rows whose Jacobian and response came from a shared factorisation, since construction.
  long long shared_rows() const { return shared_rows_; }
  // Manifolds handed to Bullet's own conversion (features this class does not model).
  long long bullet_manifolds() const { return bullet_manifolds_; }
  // Manifold points given rows, and those left out by the reduction, since construction.
  long long points_solved() const { return points_solved_; }
  long long points_reduced() const { return points_reduced_; }
  // Row resolutions (a row in one PGS iteration) by this class's sweep over the nonzero
  // Jacobian entries, since construction; the rest went through Bullet's resolve.
  long long swept_rows() const { return swept_rows_; }
  // Manifold points whose rows started from a warm-start impulse (SharedSolverOptions::
  // warm_start), since construction.
  long long warm_started_points() const { return warm_started_points_; }
  // The PGS residual: per solver call, the largest velocity correction (m/s, Bullet's
  // least-squares residual, square-rooted) any row made in the last iteration; its sum and
  // maximum over the calls that had rows, and their count.
  double residual_sum() const { return residual_sum_; }
  double residual_max() const { return residual_max_; }
  long long solves() const { return solves_; }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int num_manifolds,
                       const btContactSolverInfo& info) override;
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int num_bodies,
                                             btPersistentManifold** manifolds, int num_manifolds,
                                             btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info,
                                             btIDebugDraw* debug) override;
  // One PGS iteration: btMultiBodyConstraintSolver::solveSingleIteration, with this class's
  // contact rows resolved over their nonzero Jacobian entries (engine/contact_solver_sweep.cpp).
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug) override;

 private:
  struct Response {
    const btMultiBody* body = nullptr;
    bool fresh = false;  // updated in the current convertContacts call
    ArticulatedResponse response;
  };

  void convert_manifold(btPersistentManifold* manifold, const btContactSolverInfo& info);
  void setup_row(btMultiBodySolverConstraint& row, const btVector3& normal, btManifoldPoint& cp,
                 const btContactSolverInfo& info, btScalar& relaxation, bool friction);
  // SharedSolverOptions::warm_start for a manifold point whose three rows were just set up.
  void warm_start_point(int normal_index, const btManifoldPoint& cp);
  // Reserves the multibody's rows in m_data and fills Jacobian and response for a unit force
  // along `dir` at `point` on `link`.
  void fill_multibody(btMultiBody* mb, int link, const btVector3& point, const btVector3& dir,
                      int& velocity_index, int& jacobian_index);
  ArticulatedResponse* response_for(const btMultiBody* mb);

  // What the sweep knows of a contact row: per side (A, B), the runs of generalised velocities
  // [begin, end) where a multibody side's Jacobian can be nonzero (the base's six and the dofs
  // of the contact link and its ancestors, ascending), none for the fixed solver body (its
  // velocity change stays exactly zero). `ours` is false for rows Bullet's code built and rows
  // against a moving rigid body: those go through Bullet's own resolve.
  struct SweepRow {
    bool ours = false;
    int first[2] = {0, 0};  // into runs_
    int count[2] = {0, 0};
  };
  // The sweep's record of `row` (built by convert_manifold); reuses the runs of the previous
  // row's chain when it is on the same link.
  SweepRow sweep_row(const btMultiBodySolverConstraint& row);
  void chain_runs(const btMultiBody& mb, int link, int& first, int& count);
  // J . dv of one side over its runs, summed in Bullet's order.
  btScalar side_dot(const SweepRow& row, int side, int jac_index, int velocity_index) const;
  // dv += impulse * M^-1 J^T for a multibody side: the solver's velocity change and the body's
  // own (Bullet updates both during the iterations); the response is dense.
  void apply_side(btMultiBody* mb, int jac_index, int velocity_index, btScalar impulse);
  // Bullet's resolveSingleConstraintRowGeneric and resolveConeFrictionConstraintRows for a row
  // (pair) whose `ours` is set.
  btScalar resolve_row(const btMultiBodySolverConstraint& c, const SweepRow& p);
  btScalar resolve_cone(const btMultiBodySolverConstraint& cA, const SweepRow& pA,
                        const btMultiBodySolverConstraint& cB, const SweepRow& pB);

  bool per_row_;
  SharedSolverOptions options_;
  std::vector<std::unique_ptr<Response>> responses_;
  std::vector<SweepRow> normal_sweep_;    // per m_multiBodyNormalContactConstraints row
  std::vector<SweepRow> friction_sweep_;  // per m_multiBodyFrictionContactConstraints row
  std::vector<DofRun> runs_;
  const btMultiBody* last_chain_body_ = nullptr;
  int last_chain_link_ = 0, last_chain_first_ = 0, last_chain_count_ = 0;
  bool sweep_ours_ = false;  // this call's iterations go through our restatement
  long long shared_rows_ = 0;
  long long bullet_manifolds_ = 0;
  long long points_solved_ = 0;
  long long points_reduced_ = 0;
  long long swept_rows_ = 0;
  long long warm_started_points_ = 0;
  double residual_sum_ = 0;
  double residual_max_ = 0;
  long long solves_ = 0;
};

// SharedResponseSolver's counters summed over a pool's worlds since they were built; all zero
// when its worlds run Bullet's solver.
struct SharedSolverCounters {
  long long solves = 0;          // solver calls that had contact rows
  long long points_solved = 0;   // manifold points given rows
  long long points_reduced = 0;  // manifold points the reduction left out
  long long warm_started = 0;    // manifold points whose rows were warm started
  double residual_sum = 0;       // last-iteration PGS residual (m/s), summed over the solves
  double residual_max = 0;
};
SharedSolverCounters shared_solver_counters(const WorldPool& pool);

}  // namespace ogmp::engine
