// Data-parallel ranks hold consecutive blocks of a run's envs (rl/env_blocks.hpp): an env's
// random streams depend on its global index only, and the ranks' env states join into (and cut
// from) the state of one env batch holding them all, byte for byte.
#include <catch2/catch.hpp>

#include "rl/env_blocks.hpp"
#include "tasks/reach_avoid/reach_avoid_env.hpp"
#include "tasks/task_factory.hpp"

using namespace ogmp;

namespace {

std::unique_ptr<rl::VecEnv> reach_avoid(int envs, int first) {
  const Config c = tasks::load_task_config("reach-avoid");
  return tasks::make_env(c, envs, first);
}

// Steps an env batch with actions that depend on the global env index and the step only.
void drive(rl::VecEnv& env, int first, int steps) {
  env.reset(7);
  const int n = env.spec().num_envs;
  Eigen::MatrixXf a(env.spec().action_dim, n);
  for (int t = 0; t < steps; ++t) {
    for (int e = 0; e < n; ++e) {
      a(0, e) = std::sin(0.3f * static_cast<float>(t + first + e));
      a(1, e) = std::cos(0.7f * static_cast<float>(t * (first + e)));
    }
    env.step(a);
  }
}

}  // namespace

TEST_CASE("rank shares: whole blocks, as evenly as they go, the short block last", "[rl]") {
  const auto share = [](int total, int rank, int ranks) {
    const rl::EnvBlocks b = rl::EnvBlocks::rank_share(total, 256, rank, ranks);
    return std::pair(b.first_env, b.local_envs);
  };
  CHECK(share(512, 0, 2) == std::pair(0, 256));
  CHECK(share(512, 1, 2) == std::pair(256, 256));
  CHECK(share(1000, 0, 3) == std::pair(0, 256));  // 4 blocks over 3 ranks: 1, 1, 2
  CHECK(share(1000, 1, 3) == std::pair(256, 256));
  CHECK(share(1000, 2, 3) == std::pair(512, 488));  // the last block holds 232 envs
  CHECK(share(300, 0, 1) == std::pair(0, 300));
  CHECK(share(256, 0, 2).second == 0);  // too few envs: the trainer refuses this
}

TEST_CASE("ranks' reach-avoid envs: the same episodes, and states that join and cut exactly",
          "[tasks][reach-avoid]") {
  auto whole = reach_avoid(8, 0);
  auto low = reach_avoid(4, 0), high = reach_avoid(4, 4);
  drive(*whole, 0, 60);
  drive(*low, 0, 60);
  drive(*high, 4, 60);
  // Env 4 + e of the whole batch is env e of the second rank.
  const Eigen::MatrixXf& obs = whole->batch().obs;
  CHECK(obs.leftCols(4) == low->batch().obs);
  CHECK(obs.rightCols(4) == high->batch().obs);

  const std::string state = whole->save_state();
  CHECK(whole->merge_states({low->save_state(), high->save_state()}, {4, 4}) == state);
  CHECK(whole->slice_state(state, 8, 4, 4) == high->save_state());
  CHECK(whole->slice_state(state, 8, 0, 4) == low->save_state());
  // A cut state loads into the rank's env and continues as the whole batch does.
  auto resumed = reach_avoid(4, 4);
  resumed->load_state(whole->slice_state(state, 8, 4, 4));
  CHECK(resumed->save_state() == high->save_state());
  CHECK_THROWS_WITH(whole->merge_states({low->save_state(), high->save_state()}, {4, 5}),
                    Catch::Contains("reach-avoid env state"));
}
