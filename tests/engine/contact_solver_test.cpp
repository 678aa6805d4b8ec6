// The shared-response contact solver (engine/contact_solver.hpp): rows from one factorised
// joint-space inertia equal Bullet's per-row Jacobian and articulated-body response on a
// hand-built tree (revolute, prismatic and fixed joints, floating and fixed base); the same
// class fed Bullet's per-row rows reproduces btMultiBodyConstraintSolver bit for bit on a
// contact scene (so the rows are set up as Bullet sets them up); with shared rows the scene
// settles where Bullet's does; and the configuration key is checked.
#include "engine/contact_solver.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "common/error.hpp"
#include "contact_tree_fixture.hpp"

using namespace ogmp::engine;
using namespace ogmp::engine::test;

namespace {

double max_abs(const std::vector<btScalar>& v) {
  double m = 0;
  for (btScalar x : v) m = std::max(m, double(std::fabs(x)));
  return m;
}

void check_rows_match(bool fixed_base) {
  PosedTree tree(fixed_base);
  auto& [mb, r, v, m, shared] = tree;
  REQUIRE(ArticulatedResponse::supports(*mb));
  const int n = tree.dofs();
  REQUIRE(n == 10);
  const auto size = static_cast<size_t>(n);
  std::vector<btScalar> jac_b(size), delta_b(size), jac_s(size), delta_s(size);
  const btVector3 points[3] = {btVector3(0.31f, -0.12f, 0.05f), btVector3(0.4f, -0.3f, 0.0f),
                               btVector3(0.1f, 0.05f, 0.3f)};
  const btVector3 dirs[3] = {btVector3(0, 0, 1), btVector3(1, 0, 0),
                             btVector3(0.2f, -0.7f, 0.3f).normalized()};
  int rows = 0;
  for (int link = -1; link < mb->getNumLinks(); ++link) {
    for (const btVector3& p : points) {
      for (const btVector3& d : dirs) {
        mb->fillContactJacobianMultiDof(link, p, d, jac_b.data(), r, v, m);
        mb->calcAccelerationDeltasMultiDof(jac_b.data(), delta_b.data(), r, v);
        shared.row(link, p, d, jac_s.data(), delta_s.data());
        // Float rounding of two different float/double computations: 1e-5 of each vector's
        // largest entry (Bullet's own pass is single precision throughout).
        const double jac_tol = 1e-5 * (1 + max_abs(jac_b));
        const double delta_tol = 1e-5 * max_abs(delta_b);
        for (int i = 0; i < n; ++i) {
          INFO("link " << link << " entry " << i << " fixed base " << fixed_base);
          CHECK(std::fabs(double(jac_s[size_t(i)]) - double(jac_b[size_t(i)])) <= jac_tol);
          CHECK(std::fabs(double(delta_s[size_t(i)]) - double(delta_b[size_t(i)])) <= delta_tol);
        }
        if (fixed_base)
          for (int i = 0; i < 6; ++i) CHECK(delta_s[size_t(i)] == 0);
        ++rows;
      }
    }
  }
  CHECK(rows == 6 * 9);
  CHECK(shared.links_solved() == 6);  // six solves per link, shared by all its rows
}

// The scene stepped `steps` times under Bullet's solver and under `ours` (which the second scene
// owns), side by side: both final states, and how many manifolds Bullet's world ended with.
// The scene stepped by Bullet's solver and by ours side by side; our solver's counters are read
// before the scene that owns it goes.
struct AgainstBullet {
  std::vector<float> bullet, ours;
  int bullet_manifolds = 0;  // Bullet's scene's manifolds at the end
  long long shared_rows = 0, our_bullet_manifolds = 0, points_solved = 0, points_reduced = 0;
  long long warm_started = 0;
};

AgainstBullet run_against_bullet(std::unique_ptr<SharedResponseSolver> solver, int steps) {
  SharedResponseSolver* ours = solver.get();
  Scene bullet(std::make_unique<btMultiBodyConstraintSolver>());
  Scene mine{std::unique_ptr<btMultiBodyConstraintSolver>(std::move(solver))};
  for (int k = 0; k < steps; ++k) {
    bullet.step();
    mine.step();
  }
  return {bullet.state(),
          mine.state(),
          bullet.world->getDispatcher()->getNumManifolds(),
          ours->shared_rows(),
          ours->bullet_manifolds(),
          ours->points_solved(),
          ours->points_reduced(),
          ours->warm_started_points()};
}

}  // namespace

TEST_CASE("a shared link response equals Bullet's per-row Jacobian and response", "[contact]") {
  check_rows_match(/*fixed_base=*/false);
  check_rows_match(/*fixed_base=*/true);
}

TEST_CASE("fed Bullet's per-row rows, the solver reproduces Bullet's bit for bit", "[contact]") {
  const AgainstBullet run =
      run_against_bullet(std::make_unique<SharedResponseSolver>(/*per_row=*/true), 240);
  const std::vector<float>&a = run.bullet, &b = run.ours;
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
  CHECK(run.shared_rows == 0);
  CHECK(run.our_bullet_manifolds == 0);
  // It stood on its feet and the ball came down on it: rows were built.
  CHECK(run.bullet_manifolds >= 2);
}

TEST_CASE("with shared rows the scene settles where Bullet's does", "[contact]") {
  const AgainstBullet run = run_against_bullet(std::make_unique<SharedResponseSolver>(), 240);
  const std::vector<float>&a = run.bullet, &b = run.ours;
  CHECK(run.shared_rows > 100);
  CHECK(run.our_bullet_manifolds == 0);
  // Base position after 2 s of contact, to a millimetre; joint angles to a milliradian.
  for (int i = 0; i < 3; ++i) CHECK(std::fabs(a[size_t(i)] - b[size_t(i)]) < 1e-3f);
  for (size_t i = a.size() - 7; i < a.size() - 3; ++i) CHECK(std::fabs(a[i] - b[i]) < 1e-3f);
}

TEST_CASE("with reduction off the options leave the shared rows as they were", "[contact]") {
  auto* plain = new SharedResponseSolver();
  auto* off = new SharedResponseSolver(/*per_row=*/false, SharedSolverOptions{false});
  Scene a{std::unique_ptr<btMultiBodyConstraintSolver>(plain)};
  Scene b{std::unique_ptr<btMultiBodyConstraintSolver>(off)};
  for (int k = 0; k < 120; ++k) {
    a.step();
    b.step();
  }
  const std::vector<float> x = a.state(), y = b.state();
  CHECK(std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0);
  CHECK(off->points_reduced() == 0);
  CHECK(off->points_solved() > 0);
}

// Mean last-iteration PGS residual (m/s) of the scene over `steps`, after `settle` steps.
static double mean_residual(int iterations, int settle, int steps,
                            const SharedSolverOptions& options = {}) {
  auto* solver = new SharedResponseSolver(/*per_row=*/false, options);
  Scene scene{std::unique_ptr<btMultiBodyConstraintSolver>(solver)};
  scene.world->getSolverInfo().m_numIterations = iterations;
  for (int k = 0; k < settle; ++k) scene.step();
  const double sum0 = solver->residual_sum();
  const long long n0 = solver->solves();
  for (int k = 0; k < steps; ++k) scene.step();
  REQUIRE(solver->solves() > n0);
  return (solver->residual_sum() - sum0) / double(solver->solves() - n0);
}

TEST_CASE("the PGS residual the solver reports falls with more iterations", "[contact]") {
  // The tree standing on its two feet (and the ball on it), after 1 s to settle.
  const double r5 = mean_residual(5, 120, 120);
  const double r10 = mean_residual(10, 120, 120);
  const double r20 = mean_residual(20, 120, 120);
  INFO("residual m/s: 5 iterations " << r5 << ", 10 " << r10 << ", 20 " << r20);
  CHECK(r10 < r5);
  CHECK(r20 < r10);
  CHECK(r10 > 0);
}

TEST_CASE("with contact reduction the scene stands where Bullet's does", "[contact]") {
  const AgainstBullet run = run_against_bullet(
      std::make_unique<SharedResponseSolver>(/*per_row=*/false, SharedSolverOptions{true}), 240);
  const std::vector<float>&a = run.bullet, &b = run.ours;
  CHECK(run.points_solved > 0);
  INFO("points solved " << run.points_solved << ", reduced " << run.points_reduced);
  for (int i = 0; i < 3; ++i) CHECK(std::fabs(a[size_t(i)] - b[size_t(i)]) < 2e-3f);
}

static SharedSolverOptions warm_start(float factor) {
  SharedSolverOptions o;
  o.warm_start = factor;
  return o;
}

TEST_CASE("with warm starting the scene stands where Bullet's does", "[contact]") {
  const AgainstBullet run =
      run_against_bullet(std::make_unique<SharedResponseSolver>(false, warm_start(0.85f)), 240);
  INFO("points solved " << run.points_solved << ", warm started " << run.warm_started);
  // The tree stands on its feet for 2 s: nearly every point after the first touch carries an
  // impulse from the substep before.
  CHECK(run.warm_started > run.points_solved / 2);
  CHECK(run.warm_started < run.points_solved);  // a point's first substep has nothing to start from
  for (int i = 0; i < 3; ++i) CHECK(std::fabs(run.bullet[size_t(i)] - run.ours[size_t(i)]) < 2e-3f);
}

TEST_CASE("warm starting factor 0 leaves the solver's bits as they were", "[contact]") {
  const AgainstBullet off = run_against_bullet(std::make_unique<SharedResponseSolver>(), 120);
  const AgainstBullet zero =
      run_against_bullet(std::make_unique<SharedResponseSolver>(false, warm_start(0.0f)), 120);
  CHECK(zero.warm_started == 0);
  REQUIRE(off.ours.size() == zero.ours.size());
  CHECK(std::memcmp(off.ours.data(), zero.ours.data(), off.ours.size() * sizeof(float)) == 0);
  const AgainstBullet on =
      run_against_bullet(std::make_unique<SharedResponseSolver>(false, warm_start(0.85f)), 120);
  CHECK(std::memcmp(off.ours.data(), on.ours.data(), off.ours.size() * sizeof(float)) != 0);
}

TEST_CASE("warm starting lowers the tree's PGS residual at equal iterations", "[contact]") {
  const double cold = mean_residual(10, 120, 120);
  const double warm = mean_residual(10, 120, 120, warm_start(0.85f));
  INFO("residual m/s at 10 iterations: cold " << cold << ", warm started " << warm);
  CHECK(warm < cold);
  CHECK(warm > 0);
}

TEST_CASE("the contact solver is named bullet or ogmp", "[contact]") {
  CHECK(parse_contact_solver("bullet", "x") == ContactSolverKind::kBullet);
  CHECK(parse_contact_solver("ogmp", "x") == ContactSolverKind::kShared);
  CHECK(std::string(contact_solver_name(ContactSolverKind::kShared)) == "ogmp");
  CHECK_THROWS_WITH(parse_contact_solver("mujoco", "config key 'env.contact_solver'"),
                    Catch::Contains("env.contact_solver") && Catch::Contains("\"bullet\" or"));
}
