#pragma once
// rsl_rl's split_and_pad_trajectories / unpad_trajectories (rsl_rl/utils/utils.py) on our
// [T x N] layout (sample (t, e) in column t*N + e):
//   - each env's T-step column is cut after every done into trajectories (the last step
//     counts as done), in env-major order: env 0's trajectories in time order, then env 1's...
//   - every trajectory is zero-padded to T steps: padded column t*K + k is step t of
//     trajectory k (K trajectories); masks(t*K + k) = t < length(k);
//   - the initial hidden state of a trajectory is the stored state at its first step;
//   - unpad maps the valid steps back to the [T x N] layout.
// A subset of envs [env_begin, env_begin + env_count) can be split on its own (a minibatch made
// of whole envs); unpad then yields T x env_count columns.
#include <vector>

#include "rl/linear.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

struct Trajectories {
  int steps = 0;  // T, the padded length
  int envs = 0;   // N of the rollout the columns index
  int env_begin = 0, env_count = 0;
  std::vector<int> env;     // per trajectory: its env
  std::vector<int> start;   // ... its first step
  std::vector<int> length;  // ... its number of valid steps
  Mask masks;               // (t*K + k) = t < length[k]
  int count() const { return static_cast<int>(env.size()); }
};

// dones (T*N) in the rollout layout.
Trajectories split_trajectories(const Mask& dones, int steps, int envs, int env_begin,
                                int env_count);
// padded (rows x T*K) from src (rows x T*N); padded steps are zero.
void pad_trajectories(const MatRef& src, const Trajectories& tr, Eigen::MatrixXf& padded);
// Each trajectory's initial state: the stored state (rows x T*N) at its first step (rows x K).
void trajectory_initial_states(const MatRef& stored, const Trajectories& tr, Eigen::MatrixXf& out);
// out (rows x T*env_count), column t*env_count + (e - env_begin), from padded (rows x T*K).
void unpad_trajectories(const MatRef& padded, const Trajectories& tr, Eigen::MatrixXf& out);

}  // namespace ogmp::rl
