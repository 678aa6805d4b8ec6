// SharedResponseSolver's PGS sweep over the nonzero Jacobian entries
// (engine/contact_solver_sweep.cpp) against Bullet's sweep over all of them: the float argument
// it rests on (skipping exact-zero products leaves a sequential sum's bits alone), the pattern
// of a row against Bullet's dense Jacobian on a hand-built tree, and bit-for-bit equal
// impulses, velocities and states over many steps of the test tree and of robots standing
// and moving in the task's scene with the ball.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "contact_tree_fixture.hpp"
#include "engine/bullet_world.hpp"
#include "engine/contact_solver.hpp"
#include "engine/world_pool.hpp"
#include "pool_fixture.hpp"

using namespace ogmp::engine;
using namespace ogmp::engine::test;

namespace {

bool same_floats(const std::vector<float>& a, const std::vector<float>& b) {
  // Empty vectors have no data pointer to hand memcmp (UBSan's nonnull check).
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

// Bullet's sum (every entry, ascending, from +0) and the sweep's (the masked entries only).
// This file is compiled without FMA contraction, as the sweep is.
float dense_sum(const std::vector<float>& jac, const std::vector<float>& dv) {
  float s = 0;
  for (size_t i = 0; i < jac.size(); ++i) s += jac[i] * dv[i];
  return s;
}
float masked_sum(const std::vector<float>& jac, const std::vector<float>& dv,
                 const std::vector<char>& nonzero) {
  float s = 0;
  for (size_t i = 0; i < jac.size(); ++i)
    if (nonzero[i]) s += jac[i] * dv[i];
  return s;
}
bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

std::vector<char> in_runs(const std::vector<DofRun>& runs, int n) {
  std::vector<char> in(size_t(n), 0);
  for (const DofRun& r : runs)
    for (int i = r.begin; i < r.end; ++i) in[size_t(i)] = 1;
  return in;
}

}  // namespace

TEST_CASE("a float sum from +0 skips exact-zero products without changing a bit", "[contact]") {
  // Products of +0 with negative (or -0) velocities are -0: Bullet's sum still ends at +0.
  {
    const std::vector<float> jac = {0, 0, 0}, dv = {-1.5f, -0.0f, -3};
    const float s = dense_sum(jac, dv);
    CHECK(same_bits(s, 0.0f));
    CHECK(same_bits(s, masked_sum(jac, dv, {0, 0, 0})));
  }
  // Nonzero products cancelling exactly give +0 with or without the zeros between them.
  {
    const std::vector<float> jac = {1, 0, -1, 0}, dv = {0.3f, -2, 0.3f, -7};
    const float s = dense_sum(jac, dv);
    CHECK(same_bits(s, 0.0f));
    CHECK(same_bits(s, masked_sum(jac, dv, {1, 0, 1, 0})));
  }
  // Random rows of 29 entries, a random half structurally zero, velocities of both signs with
  // exact zeros of both signs, some rows whose nonzero products cancel.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  int mismatches = 0, zero_sums = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 29;
    std::vector<float> jac(static_cast<size_t>(n)), dv(static_cast<size_t>(n));
    std::vector<char> nonzero(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      nonzero[size_t(i)] = (rng() & 1) != 0;
      jac[size_t(i)] = nonzero[size_t(i)] ? u(rng) : 0.0f;
      const unsigned kind = rng() % 8;
      dv[size_t(i)] = kind == 0 ? 0.0f : kind == 1 ? -0.0f : u(rng) * (kind == 2 ? 1e-30f : 1.0f);
    }
    if (trial % 4 == 0) {  // make the nonzero products cancel: pairs (j, x), (-j, x)
      for (int i = 0; i + 1 < n; i += 2) {
        jac[size_t(i + 1)] = nonzero[size_t(i)] ? -jac[size_t(i)] : 0.0f;
        nonzero[size_t(i + 1)] = nonzero[size_t(i)];
        dv[size_t(i + 1)] = dv[size_t(i)];
      }
      jac[size_t(n - 1)] = 0;
      nonzero[size_t(n - 1)] = 0;
    }
    const float a = dense_sum(jac, dv), b = masked_sum(jac, dv, nonzero);
    if (!same_bits(a, b)) ++mismatches;
    if (a == 0) ++zero_sums;
  }
  CHECK(mismatches == 0);
  CHECK(zero_sums > 1000);  // the cancelling rows did reach exact zeros
}

TEST_CASE("a row's sweep pattern is where Bullet's dense Jacobian is nonzero", "[contact]") {
  // The tree: link 0 hip (dof 0) -> 1 knee (dof 1) -> 2 foot (dof 2); link 3 hip (dof 3) ->
  // 4 foot (fixed). Generalised velocities: 6 base, then dof k at 6 + k.
  PosedTree tree(/*fixed_base=*/false);
  auto& [mb, r, v, m, shared] = tree;
  const std::vector<std::vector<DofRun>> expected = {
      {{0, 6}},           // base
      {{0, 7}},           // link 0
      {{0, 8}},           // link 1
      {{0, 9}},           // link 2
      {{0, 6}, {9, 10}},  // link 3
      {{0, 6}, {9, 10}},  // link 4 (fixed joint: its parent's chain)
  };
  const int n = tree.dofs();
  const auto size = static_cast<size_t>(n);
  std::vector<btScalar> jac(size), jac_s(size), delta_s(size);
  const btVector3 points[2] = {btVector3(0.31f, -0.12f, 0.05f), btVector3(0.1f, 0.05f, 0.3f)};
  const btVector3 dirs[2] = {btVector3(0, 0, 1), btVector3(0.2f, -0.7f, 0.3f).normalized()};
  for (int link = -1; link < mb->getNumLinks(); ++link) {
    std::vector<DofRun> runs;
    append_contact_jacobian_runs(*mb, link, runs);
    const std::vector<DofRun>& want = expected[size_t(link + 1)];
    REQUIRE(runs.size() == want.size());
    for (size_t k = 0; k < runs.size(); ++k) {
      CHECK(runs[k].begin == want[k].begin);
      CHECK(runs[k].end == want[k].end);
    }
    const std::vector<char> in = in_runs(runs, n);
    for (const btVector3& p : points) {
      for (const btVector3& d : dirs) {
        mb->fillContactJacobianMultiDof(link, p, d, jac.data(), r, v, m);
        shared.row(link, p, d, jac_s.data(), delta_s.data());
        const bool generic = d.x() != 0;  // no zero component: nothing vanishes by chance
        for (int i = 0; i < n; ++i) {
          INFO("link " << link << " entry " << i << " direction " << d.x() << " " << d.z());
          // Exactly the pattern: an exact zero outside, in Bullet's Jacobian and in ours, and
          // (for a generic direction) nonzero inside.
          if (!in[size_t(i)]) {
            CHECK(jac[size_t(i)] == 0);
            CHECK(jac_s[size_t(i)] == 0);
          } else if (generic) {
            CHECK(jac[size_t(i)] != 0);
            CHECK(jac_s[size_t(i)] != 0);
          }
        }
      }
    }
  }
  // Runs on the solver's buffer append after what is there.
  std::vector<DofRun> two;
  append_contact_jacobian_runs(*mb, 2, two);
  append_contact_jacobian_runs(*mb, 4, two);
  REQUIRE(two.size() == 3);
  CHECK(two[1].begin == 0);
  CHECK(two[2].begin == 9);
}

namespace {

// Steps two scenes side by side; the number of steps after which their states or contact
// impulses differed in any bit.
int differing_steps(Scene& a, Scene& b, int steps) {
  int differ = 0;
  for (int k = 0; k < steps; ++k) {
    a.step();
    b.step();
    if (!same_floats(a.state(), b.state()) || !same_floats(a.impulses(), b.impulses())) ++differ;
  }
  return differ;
}

SharedSolverOptions bullet_sweep() {
  SharedSolverOptions o;
  o.bullet_sweep = true;
  return o;
}

}  // namespace

TEST_CASE("on the test tree the sweep gives Bullet's sweep's bits, step by step", "[contact]") {
  SECTION("shared rows: our sweep against Bullet's sweep of the same rows") {
    auto* bullets = new SharedResponseSolver(/*per_row=*/false, bullet_sweep());
    auto* ours = new SharedResponseSolver();
    Scene a{std::unique_ptr<btMultiBodyConstraintSolver>(bullets)};
    Scene b{std::unique_ptr<btMultiBodyConstraintSolver>(ours)};
    CHECK(differing_steps(a, b, 240) == 0);
    CHECK(bullets->swept_rows() == 0);
    CHECK(ours->swept_rows() > 1000);
    CHECK(a.impulses().size() > 6);  // feet on the plane, the ball on a foot
  }
  SECTION("Bullet's rows: our sweep against btMultiBodyConstraintSolver itself") {
    // Holds where no FMA rounds Bullet's inline helpers differently from Debian's library: GCC
    // inlines them; clang's sanitizer builds emit some out of line and are therefore built for
    // the baseline instruction set (tools/sanitizer_build.sh).
    auto* ours = new SharedResponseSolver(/*per_row=*/true);
    Scene a{std::make_unique<btMultiBodyConstraintSolver>()};
    Scene b{std::unique_ptr<btMultiBodyConstraintSolver>(ours)};
    CHECK(differing_steps(a, b, 240) == 0);
    CHECK(ours->swept_rows() > 1000);
  }
  SECTION("other iteration counts") {
    const int iterations = GENERATE(1, 4, 25);
    auto* bullets = new SharedResponseSolver(/*per_row=*/false, bullet_sweep());
    auto* ours = new SharedResponseSolver();
    Scene a{std::unique_ptr<btMultiBodyConstraintSolver>(bullets)};
    Scene b{std::unique_ptr<btMultiBodyConstraintSolver>(ours)};
    for (Scene* s : {&a, &b}) s->world->getSolverInfo().m_numIterations = iterations;
    CHECK(differing_steps(a, b, 120) == 0);
    CHECK(ours->swept_rows() > 0);
  }
}

namespace {

// The task's scene with the ball under the ogmp solver, our sweep or Bullet's: the first
// `stand` steps at the default pose, then joint targets wiggling, a third of the envs reset
// halfway through. The steps whose pool states differ in any bit, and our sweep's rows.
struct PoolRun {
  int differing = 0;
  long long swept = 0;
};

PoolRun compare_pools(const std::string& robot, int envs, int stand, int steps) {
  SceneSpec scene = randomised_scene(robot, "soccer_ball");
  scene.contact_solver = ContactSolverKind::kShared;
  SceneSpec with_bullet = scene;
  with_bullet.shared_solver.bullet_sweep = true;
  WorldPool ours(scene, envs, 99), bullets(with_bullet, envs, 99);
  PoolRun run;
  for (int k = 0; k < steps; ++k) {
    const double amplitude = k < stand ? 0.0 : 0.3;
    ours.step(wiggle(ours, k, amplitude));
    bullets.step(wiggle(bullets, k, amplitude));
    if (k == (stand + steps) / 2) {
      ours.reset(every(envs, 3, 1));
      bullets.reset(every(envs, 3, 1));
    }
    if (!same_state(ours.state(), bullets.state())) ++run.differing;
  }
  for (int i = 0; i < envs; ++i) {
    const auto* s = dynamic_cast<const SharedResponseSolver*>(&ours.env_world(i).contact_solver());
    REQUIRE(s != nullptr);
    run.swept += s->swept_rows();
    const auto* b =
        dynamic_cast<const SharedResponseSolver*>(&bullets.env_world(i).contact_solver());
    REQUIRE(b != nullptr);
    CHECK(b->swept_rows() == 0);
  }
  return run;
}

}  // namespace

TEST_CASE("on standing and moving robots the sweep gives Bullet's sweep's bits", "[contact]") {
  const std::string robot = GENERATE(std::string("unitree_g1"), std::string("berkeley_humanoid"));
  INFO(robot);
  const PoolRun run = compare_pools(robot, 6, 40, 100);
  CHECK(run.differing == 0);
  CHECK(run.swept > 10000);
}
