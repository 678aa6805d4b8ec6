#include "rl/trajectories.hpp"

#include "common/error.hpp"

namespace ogmp::rl {

Trajectories split_trajectories(const Mask& dones, int steps, int envs, int env_begin,
                                int env_count) {
  if (dones.size() != static_cast<Eigen::Index>(steps) * envs || env_begin < 0 ||
      env_begin + env_count > envs) {
    throw Error("split_trajectories: dones or the env range do not fit a " + std::to_string(steps) +
                " x " + std::to_string(envs) + " rollout");
  }
  Trajectories tr;
  tr.steps = steps;
  tr.envs = envs;
  tr.env_begin = env_begin;
  tr.env_count = env_count;
  for (int e = env_begin; e < env_begin + env_count; ++e) {
    int start = 0;
    for (int t = 0; t < steps; ++t) {
      // rsl_rl forces dones[-1] = 1, so the last trajectory of every env ends at T - 1.
      if (dones[static_cast<Eigen::Index>(t) * envs + e] || t == steps - 1) {
        tr.env.push_back(e);
        tr.start.push_back(start);
        tr.length.push_back(t + 1 - start);
        start = t + 1;
      }
    }
  }
  const int k = tr.count();
  tr.masks = Mask::Zero(static_cast<Eigen::Index>(steps) * k);
  for (int j = 0; j < k; ++j) {
    for (int t = 0; t < tr.length[static_cast<size_t>(j)]; ++t)
      tr.masks[static_cast<Eigen::Index>(t) * k + j] = 1;
  }
  return tr;
}

void pad_trajectories(const MatRef& src, const Trajectories& tr, Eigen::MatrixXf& padded) {
  const int k = tr.count();
  padded.setZero(src.rows(), static_cast<Eigen::Index>(tr.steps) * k);
  for (int j = 0; j < k; ++j) {
    const auto jj = static_cast<size_t>(j);
    for (int t = 0; t < tr.length[jj]; ++t) {
      padded.col(static_cast<Eigen::Index>(t) * k + j) =
          src.col(static_cast<Eigen::Index>(tr.start[jj] + t) * tr.envs + tr.env[jj]);
    }
  }
}

void trajectory_initial_states(const MatRef& stored, const Trajectories& tr, Eigen::MatrixXf& out) {
  out.resize(stored.rows(), tr.count());
  for (int j = 0; j < tr.count(); ++j) {
    const auto jj = static_cast<size_t>(j);
    out.col(j) = stored.col(static_cast<Eigen::Index>(tr.start[jj]) * tr.envs + tr.env[jj]);
  }
}

void unpad_trajectories(const MatRef& padded, const Trajectories& tr, Eigen::MatrixXf& out) {
  const int k = tr.count();
  out.resize(padded.rows(), static_cast<Eigen::Index>(tr.steps) * tr.env_count);
  for (int j = 0; j < k; ++j) {
    const auto jj = static_cast<size_t>(j);
    const int e = tr.env[jj] - tr.env_begin;
    for (int t = 0; t < tr.length[jj]; ++t) {
      out.col(static_cast<Eigen::Index>(tr.start[jj] + t) * tr.env_count + e) =
          padded.col(static_cast<Eigen::Index>(t) * k + j);
    }
  }
}

}  // namespace ogmp::rl
