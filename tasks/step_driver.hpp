#pragma once
// The step every task shares, written once. Per call, in the order the oracle needs
// (oracle/hybrid_automaton.hpp):
//   1. check the actions: shape A x N, every entry finite (the env is named otherwise)
//   2. task.simulate(actions)                    the model or physics engine   [timed: physics]
//   3. task.prepare()                            state derived from physics    [timed from here:
//   task]
//   4. oracle: advance the phase; the reference at the new phase; the preference term
//   5. per env, in parallel: task.kernel(e, reference, mode, preference) writes the reward terms,
//      the reward and the trace and returns whether the episode terminated; the driver counts
//      the step and truncates at the time limit
//   6. mode before the oracle's update, the update, mode after it
//      task.end_on_transition(batch, done): episodes that end on a mode change
//   7. finished episodes: task.end_episode(e, metrics) and task.end_cause(e, batch) from their
//      final state, then task.begin_episodes(done) (same-step auto-reset, rl/vec_env.hpp)
//   8. task.write_observations()
// A task holds one StepDriver and makes the hooks above available to it (friend class StepDriver).
#include <Eigen/Core>
#include <chrono>
#include <string>

#include "common/error.hpp"
#include "rl/vec_env.hpp"
#include "tasks/for_each_env.hpp"

namespace ogmp::tasks {

class StepDriver {
 public:
  StepDriver(std::string task, int num_envs, int action_dim, int max_episode_steps, int chunk)
      : task_(std::move(task)),
        action_dim_(action_dim),
        max_episode_steps_(max_episode_steps),
        chunk_(chunk) {
    episode_step = Eigen::ArrayXi::Zero(num_envs);
    done = rl::Mask::Zero(num_envs);
    preference = Eigen::ArrayXf::Zero(num_envs);
  }

  // Throws naming the task (and the env) unless actions is A x N with finite entries.
  void check_actions(const Eigen::MatrixXf& actions) const {
    const auto n = episode_step.size();
    if (actions.rows() != action_dim_ || actions.cols() != n) {
      throw Error(task_ + ": actions must be " + std::to_string(action_dim_) + " x " +
                  std::to_string(n) + ", got " + std::to_string(actions.rows()) + " x " +
                  std::to_string(actions.cols()));
    }
    if (actions.allFinite()) return;
    for (Eigen::Index e = 0; e < n; ++e) {
      if (!actions.col(e).allFinite()) {
        throw Error(task_ + ": env " + std::to_string(e) +
                    " received a non-finite action; refusing to step");
      }
    }
  }

  template <typename Task>
  void step(Task& task, const Eigen::MatrixXf& actions, rl::StepBatch& batch) {
    using Clock = std::chrono::steady_clock;
    check_actions(actions);
    const int n = static_cast<int>(episode_step.size());
    auto t0 = Clock::now();
    task.simulate(actions);
    const auto t1 = Clock::now();
    timing.physics += std::chrono::duration<double>(t1 - t0).count();

    task.prepare();
    auto& oracle = task.oracle_for_step();
    oracle.advance_phase();
    const Eigen::MatrixXf& ref = oracle.current_reference();
    const Eigen::ArrayXi& mode = oracle.automaton().mode();
    oracle.automaton().preference(preference);
    for_each_env(n, chunk_, [&](int e) {
      const bool terminated = task.kernel(e, ref.col(e), mode[e], preference[e]);
      episode_step[e] += 1;
      const bool truncated = !terminated && episode_step[e] >= max_episode_steps_;
      batch.terminated[e] = terminated ? 1 : 0;
      batch.truncated[e] = truncated ? 1 : 0;
      done[e] = (terminated || truncated) ? 1 : 0;
    });

    batch.mode_from = oracle.automaton().mode();
    oracle.update(task.feedback());
    batch.mode_to = oracle.automaton().mode();
    // Episodes that end on a mode change (the multi-policy baseline's single-mode training)
    // end here, before the finished episodes are counted.
    task.end_on_transition(batch, done);

    if (done.any()) {
      for (int e = 0; e < n; ++e) {
        if (!done[e]) continue;
        task.end_episode(e, batch.episode_metrics.col(e));
        batch.end_cause[e] = task.end_cause(e, batch);
      }
      task.begin_episodes(done);
    }
    batch.mode = oracle.automaton().mode();  // after the resets: the mode the next step starts in
    task.write_observations();
    timing.task += std::chrono::duration<double>(Clock::now() - t1).count();
  }

  int chunk() const { return chunk_; }
  int max_episode_steps() const { return max_episode_steps_; }

  Eigen::ArrayXi episode_step;  // steps taken in the current episode (N)
  rl::Mask done;                // the episode ended in the last step (N)
  Eigen::ArrayXf preference;    // the oracle's preference term of the last step, unweighted (N)
  rl::EnvTiming timing;         // cumulative seconds in simulate() and in the rest of the step

 private:
  std::string task_;
  int action_dim_;
  int max_episode_steps_;
  int chunk_;
};

}  // namespace ogmp::tasks
