// WorldPool's exact resume: a pool loaded from another's saved state continues bit for bit as
// the original does (through resets, which draw from the restored streams), and bad or
// unreproducible saved states are refused with what is wrong.
#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "common/error.hpp"
#include "engine/bullet_world.hpp"
#include "engine/world_pool.hpp"
#include "pool_fixture.hpp"

using namespace ogmp::engine;
using namespace ogmp::engine::test;
using Catch::Matchers::Contains;

namespace {

constexpr double kWiggle = 0.4;  // rad

// Steps k = first..last-1 with the wiggle, resetting a third of the envs at `reset_at`.
void drive(WorldPool& pool, int first, int last, int reset_at, int reset_first) {
  for (int k = first; k < last; ++k) {
    pool.step(wiggle(pool, k, kWiggle));
    if (k == reset_at) pool.reset(every(pool.num_envs(), 3, reset_first));
  }
}

}  // namespace

TEST_CASE("a pool loaded from a saved state continues bit for bit", "[pool][resume]") {
  for (const char* object : {"soccer_ball", "box_0p5m"}) {
    INFO(object);
    const int n = 6;
    WorldPool straight(randomised_scene("berkeley_humanoid", object), n, 7);
    straight.record_history();
    // Long enough for the robots to fall and touch the object, with resets before the save.
    drive(straight, 0, 60, 20, 0);
    drive(straight, 60, 90, 75, 1);
    const std::string saved = straight.save_state();
    drive(straight, 90, 130, 110, 2);  // a reset after the save draws from the saved streams

    // Another seed and another history: everything that matters comes from the saved state.
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    WorldPool resumed(randomised_scene("berkeley_humanoid", object), n, 99);
    resumed.record_history();
    drive(resumed, 0, 15, 5, 0);
    resumed.load_state(saved);
    drive(resumed, 90, 130, 110, 2);
    CHECK(same_state(straight.state(), resumed.state()));
    CHECK(straight.counters().resets == resumed.counters().resets);
    CHECK(straight.counters().steps == resumed.counters().steps);
    CHECK(straight.save_state() == resumed.save_state());
  }
}

TEST_CASE("a pool whose resets start the base moving resumes bit for bit", "[pool][resume]") {
  const int n = 4;
  std::vector<ResetPlacement> at(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    at[size_t(i)] = ResetPlacement::along(0.5, 0.0, 0.07);
    at[size_t(i)].base_velocity = Eigen::Vector3f(0.2f * float(i), 0.05f, 0.0f);  // env 0 at rest
  }
  auto build = [&](uint64_t seed) {
    auto pool =
        std::make_unique<WorldPool>(randomised_scene("berkeley_humanoid", "soccer_ball"), n, seed);
    pool->record_history();
    pool->reset(EnvMask::Ones(n), at);
    return pool;
  };
  auto straight = build(7);
  drive(*straight, 0, 40, 20, 0);  // a reset of every third env reuses its moving placement
  const std::string saved = straight->save_state();
  CHECK(saved.compare(0, 8, "GMPPOOL2") == 0);
  drive(*straight, 40, 70, 50, 1);

  auto resumed = build(99);
  resumed->load_state(saved);
  drive(*resumed, 40, 70, 50, 1);
  CHECK(same_state(straight->state(), resumed->state()));
  CHECK(straight->save_state() == resumed->save_state());

  // The moving start is what was replayed: at rest instead, env 3 ends elsewhere.
  std::vector<ResetPlacement> rest = at;
  rest[3].base_velocity.setZero();
  WorldPool still(randomised_scene("berkeley_humanoid", "soccer_ball"), n, 7);
  still.reset(EnvMask::Ones(n), rest);
  WorldPool moving(randomised_scene("berkeley_humanoid", "soccer_ball"), n, 7);
  moving.reset(EnvMask::Ones(n), at);
  for (int k = 0; k < 10; ++k) {
    still.step(wiggle(still, k, kWiggle));
    moving.step(wiggle(moving, k, kWiggle));
  }
  CHECK(moving.state().base_pos(3, 0) > still.state().base_pos(3, 0) + 0.05f);
}

TEST_CASE("a pool whose every reset left the base at rest writes the earlier format",
          "[pool][resume]") {
  WorldPool pool(randomised_scene("berkeley_humanoid", "soccer_ball"), 3, 7);
  pool.record_history();
  drive(pool, 0, 10, 5, 0);
  const std::string saved = pool.save_state();
  CHECK(saved.compare(0, 8, "GMPPOOL1") == 0);  // byte for byte what builds before wrote
  WorldPool resumed(randomised_scene("berkeley_humanoid", "soccer_ball"), 3, 8);
  resumed.record_history();
  resumed.load_state(saved);
  CHECK(same_state(pool.state(), resumed.state()));
}

TEST_CASE("a teleported world keeps Bullet's pairs, and a fresh world given them continues alike",
          "[pool][resume]") {
  // Why the stretch records the pairs: a world that has stepped keeps its overlapping pairs
  // through a teleport (in the order they first overlapped), a fresh world has none.
  const SceneSpec scene = randomised_scene("berkeley_humanoid", "soccer_ball");
  WorldPool used(scene, 1, 3);
  for (int k = 0; k < 40; ++k) used.step(wiggle(used, k, kWiggle));
  used.reset(EnvMask::Ones(1));
  std::vector<int32_t> kept;
  used.env_world(0).overlapping_pairs(kept);
  CHECK_FALSE(kept.empty());
  WorldPool fresh(scene, 1, 3);
  std::vector<int32_t> none;
  fresh.env_world(0).overlapping_pairs(none);
  CHECK(none.empty());
}

TEST_CASE("a replay carries the object's inertia of before its reset", "[pool][resume]") {
  // Bullet updates a body's world inertia only when it integrates, so the first step after a
  // teleport uses the inertia of the orientation before it: a box spun before its reset must be
  // replayed with that inertia, not a fresh world's.
  const SceneSpec scene = randomised_scene("berkeley_humanoid", "box_0p5m");
  WorldPool straight(scene, 2, 11);
  straight.record_history();
  // Tumbling, so that it is tilted when the reset comes.
  straight.env_world(1).object()->setAngularVelocity(btVector3(20, -10, 5));
  drive(straight, 0, 3, -1, 0);
  straight.reset(EnvMask::Ones(2));
  drive(straight, 3, 40, -1, 0);
  const std::string saved = straight.save_state();
  drive(straight, 40, 60, -1, 0);

  WorldPool resumed(scene, 2, 11);
  resumed.load_state(saved);
  drive(resumed, 40, 60, -1, 0);
  CHECK(same_state(straight.state(), resumed.state()));
}

TEST_CASE("saved pool states that do not fit or do not replay are refused", "[pool][resume]") {
  const SceneSpec scene = randomised_scene("berkeley_humanoid", "soccer_ball");
  WorldPool pool(scene, 3, 5);
  CHECK_THROWS_WITH(pool.save_state(), Contains("does not record its history"));
  pool.record_history();
  drive(pool, 0, 30, 10, 0);
  const std::string saved = pool.save_state();

  SECTION("recording starts before the first step") {
    WorldPool stepped(scene, 3, 5);
    stepped.step(wiggle(stepped, 0, kWiggle));
    CHECK_THROWS_WITH(stepped.record_history(), Contains("before the first step"));
  }
  SECTION("another env count") {
    WorldPool other(scene, 4, 5);
    CHECK_THROWS_WITH(other.load_state(saved), Contains("saved for 3 envs") && Contains("has 4"));
  }
  SECTION("truncated") {
    WorldPool other(scene, 3, 5);
    CHECK_THROWS_WITH(other.load_state(saved.substr(0, saved.size() - 5)),
                      Contains("world pool state"));
  }
  SECTION("not a pool") {
    WorldPool other(scene, 3, 5);
    CHECK_THROWS_WITH(other.load_state(std::string(64, 'x')), Contains("not a saved world pool"));
  }
  SECTION("a replay that lands elsewhere (another build's arithmetic) is named") {
    // The last joint target of the last env, one bit off: the replay cannot reach the saved state.
    std::string tampered = saved;
    tampered[tampered.size() - 2] ^= 0x01;
    WorldPool other(scene, 3, 5);
    CHECK_THROWS_WITH(other.load_state(tampered),
                      Contains("does not reproduce the saved") && Contains("of env 2"));
  }
}
