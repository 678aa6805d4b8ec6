// A measurement, not a check (hidden: run it by its tag, "[.sim2sim]"): the committed Berkeley
// Humanoid soccer-kick policy evaluated on the same episodes with Bullet and with MuJoCo
// stepping the worlds, and what differs in its contacts: the feet's stance and swing times while
// it walks, the ball's speed after each touch, and when and where falls happen.
// docs/interop.md ("Our policies in MuJoCo") reports its output.
#include <catch2/catch.hpp>
#include <cstdio>
#include <vector>

#include "app/run_config.hpp"
#include "engine_mujoco/mujoco_pool.hpp"
#include "rl/evaluation.hpp"
#include "rl/policy.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"
#include "tests/support/committed_runs.hpp"

using namespace ogmp;

namespace {

struct Tally {
  double steps[3] = {0, 0, 0};              // reach-mode steps with 0, 1, 2 feet down
  double stance_sum = 0, stance_n = 0;      // completed stance phases (steps), reach mode
  double swing_sum = 0, swing_n = 0;        // completed swing phases (steps), reach mode
  double touch_speed_sum = 0, touch_n = 0;  // ball speed 5 steps after a touch began (m/s)
  double kick_speed_sum = 0, kick_n = 0;    // ball speed 5 steps after entering detach
  int falls = 0, falls_by_mode[3] = {0, 0, 0};
  double fall_since_touch_sum = 0;  // steps from the last touch to the fall
};

Tally measure(const std::string& physics, int episodes, uint64_t seed) {
  const std::string run = test::bh_soccer_kick_run();
  const Config config = app::load_run_config(run);
  auto env = physics == "mujoco"
                 ? tasks::make_env(config, engine_mujoco::mujoco_pool_factory(), episodes)
                 : tasks::make_env(config, episodes);
  const auto& loco = dynamic_cast<const tasks::LocoManipulationEnv&>(*env);
  rl::Policy policy(rl::latest_checkpoint(run));
  const int n = episodes;
  int feet = 0;  // the pool exists once evaluate has reset the env
  Tally t;
  std::vector<int> stance, swing;
  std::vector<int> since_touch(size_t(n), 1000), touch_timer(size_t(n), -1),
      kick_timer(size_t(n), -1);
  rl::evaluate(*env, policy, seed, [&](const rl::StepBatch& b, const rl::Mask& counted) {
    const engine::PoolState& s = loco.pool().state();
    if (feet == 0) {
      feet = loco.pool().num_feet();
      stance.assign(size_t(n * feet), 0);
      swing.assign(size_t(n * feet), 0);
    }
    for (int e = 0; e < n; ++e) {
      if (!counted[e]) continue;
      const bool done = b.terminated[e] || b.truncated[e];
      if (done) {  // the state is the next episode's: only the fall is read
        if (b.terminated[e]) {
          ++t.falls;
          ++t.falls_by_mode[b.mode_from[e]];
          t.fall_since_touch_sum += since_touch[size_t(e)];
        }
        continue;
      }
      const float speed = s.object_lin_vel.row(e).matrix().norm();
      since_touch[size_t(e)] = s.object_contact(e) ? 0 : since_touch[size_t(e)] + 1;
      if (s.contact_onsets(e) > 0) touch_timer[size_t(e)] = 5;
      if (touch_timer[size_t(e)]-- == 0) {
        t.touch_speed_sum += speed;
        t.touch_n += 1;
      }
      if (b.mode_from[e] != 2 && b.mode_to[e] == 2) kick_timer[size_t(e)] = 5;
      if (kick_timer[size_t(e)]-- == 0) {
        t.kick_speed_sum += speed;
        t.kick_n += 1;
      }
      if (b.mode_from[e] != 0) continue;  // the gait: while walking to the ball
      int down = 0;
      for (int f = 0; f < feet; ++f) {
        const size_t k = size_t(e * feet + f);
        if (s.foot_contact(e, f)) {
          ++down;
          if (swing[k] > 0) {
            t.swing_sum += swing[k];
            t.swing_n += 1;
            swing[k] = 0;
          }
          ++stance[k];
        } else {
          if (stance[k] > 0) {
            t.stance_sum += stance[k];
            t.stance_n += 1;
            stance[k] = 0;
          }
          ++swing[k];
        }
      }
      t.steps[std::min(down, 2)] += 1;
    }
  });
  return t;
}

void print(const char* name, const Tally& t) {
  const double reach = t.steps[0] + t.steps[1] + t.steps[2];
  std::printf(
      "%-7s reach steps with 0/1/2 feet down %.3f/%.3f/%.3f, stance %.2f steps, swing %.2f "
      "steps | ball 5 steps after a touch %.3f m/s (%g touches), 5 steps into detach %.3f m/s "
      "(%g) | falls %d (reach %d, manipulate %d, detach %d), %.1f steps after the last touch\n",
      name, t.steps[0] / reach, t.steps[1] / reach, t.steps[2] / reach, t.stance_sum / t.stance_n,
      t.swing_sum / t.swing_n, t.touch_speed_sum / t.touch_n, t.touch_n,
      t.kick_speed_sum / t.kick_n, t.kick_n, t.falls, t.falls_by_mode[0], t.falls_by_mode[1],
      t.falls_by_mode[2], t.falls ? t.fall_since_touch_sum / t.falls : 0.0);
}

}  // namespace

TEST_CASE("the BH soccer-kick policy's contacts in Bullet and MuJoCo", "[.sim2sim]") {
  const int episodes = 300;  // env i starts as env i of the 1 000-episode evaluations (seed 7)
  const uint64_t seed = 7;
  print("bullet", measure("bullet", episodes, seed));
  print("mujoco", measure("mujoco", episodes, seed));
}
