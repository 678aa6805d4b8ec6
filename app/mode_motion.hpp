#pragma once
// How fast the robot's base and the object moved across the ground in each oracle mode of an
// evaluation, and how fast the base closed in on the mode's goal, beside the oracle's reference
// speed (loco-manipulation tasks). The reference of reach and manipulate heads for the object and
// the target at the robot's `speed` and is replanned from where the base is once a second, so a
// policy that closes in at half that speed lags by half a second's travel at each replan: at
// 0.8 m/s, the base x bound of training (0.4 m) ends such episodes.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/pool_state.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::app {

struct ModeMotion {
  std::vector<std::string> modes;      // the oracle's modes; empty for other tasks
  std::vector<long long> steps;        // per mode: control steps counted
  std::vector<double> base_speed_sum;  // per mode: the steps' horizontal base speeds, summed (m/s)
  std::vector<double> object_speed_sum;  // the same for the object's centre of mass
  // per mode: the base's horizontal velocity along the direction to the mode's goal (reach: the
  // object; manipulate, detach: the target), summed (m/s; negative when moving away)
  std::vector<double> approach_speed_sum;
  double reference_speed = 0;  // the oracle's base speed in reach and manipulate (m/s)

  // Sized for `mode_names`, nothing counted yet.
  ModeMotion(std::vector<std::string> mode_names, double reference);
  ModeMotion() = default;
  // Adds one control step of one env in `mode` (an index into `modes`).
  void add(int mode, double base_speed, double object_speed, double approach_speed);
  // Adds the step's envs still in their first episode, in the mode each was in during the step
  // (StepBatch::mode_from), with the horizontal velocities and positions of `st` at the step's
  // end and the task's targets (2 x N, world). The envs whose episode ended in this step are left
  // out (the env has reset them).
  void add_step(const engine::PoolState& st, const Eigen::MatrixXf& target, const rl::StepBatch& b,
                const rl::Mask& counted);
  // Means over the mode's steps (0 where none).
  double base_speed(size_t mode) const { return mean(base_speed_sum, mode); }
  double object_speed(size_t mode) const { return mean(object_speed_sum, mode); }
  double approach_speed(size_t mode) const { return mean(approach_speed_sum, mode); }

 private:
  double mean(const std::vector<double>& sums, size_t mode) const;
};

// ModeMotion::add_step with the pool of a loco-manipulation env (sized on its first step); other
// tasks add nothing.
void count_mode_motion(const rl::VecEnv& env, const rl::StepBatch& b, const rl::Mask& counted,
                       ModeMotion& out);
// The table: per mode entered, its steps and mean speeds (nothing without modes).
void print_mode_motion(const ModeMotion& motion);
// {mode_motion: {reference_speed_m_per_s, modes: {mode: {steps, base_speed_m_per_s,
// base_approach_speed_m_per_s, object_speed_m_per_s}}}}; an empty object without modes.
nlohmann::json mode_motion_json(const ModeMotion& motion);

}  // namespace ogmp::app
