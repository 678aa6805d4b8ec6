#pragma once
// Everything a loco-manipulation task reads from assets/tasks/<task>.toml: shared sections
// ([env], [oracle], [reward], [termination], [success]) plus the chosen robot's section
// ([robots.<robot>]: speed, episode length, start and target distances, object, ...).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/config.hpp"
#include "oracle/reach_manipulate_detach.hpp"
#include "tasks/loco_manipulation/episode_success.hpp"

namespace ogmp::tasks {

struct RewardWeights {
  float base_position = 0.3f, base_orientation = 0.3f, base_linear_velocity = 0.15f, base_angular_velocity = 0.15f;
  float torque_magnitude = 0.1f, torque_rate = 0.1f, joint_velocity = 0.1f, default_joint_position = -0.1f;
  float preference = -5.0f;
  float object_proximity = 0.5f, object_position = 1.0f, object_velocity = 1.0f, object_rest = -0.5f;
};

struct LocoManipulationSettings {
  std::string task, robot, object, terrain;
  int num_envs = 4096;
  double physics_dt = 1.0 / 120.0;
  int decimation = 4;
  int max_episode_steps = 450;
  float heading_min = 0.0f, heading_max = 0.0f;  // rad, drawn per episode
  float object_start = 1.0f;                      // object distance along the heading (m)
  float target_distance = 3.0f;                   // target distance along the heading (m)
  float object_spawn_height = 0.07f;              // object z at reset (m)
  float action_scale = 1.0f;
  bool action_offset_default = false;
  double train_joint_offset = 0.0, eval_joint_offset = 0.05;
  bool random_initial_episode_length = true;
  bool regularize = true;
  bool free_yaw_in_detach = false;  // box: the orientation reward ignores yaw in detach
  float fall_height = 0.3f;
  float proximity_radius = 0.5f;
  oracle::RmdParams oracle;
  RewardWeights weights;
  Eigen::Vector3f base_rho{0.4f, 0.4f, 0.2f};  // 0 = axis unchecked
  Eigen::Vector2f object_rho{0.4f, 0.0f};      // checked in detach only
  SuccessCriteria success;  // [success], with the oracle's detach threshold as the target region
  // The multi-policy baseline (docs/multi-policy.md): -1 trains the single multi-mode policy;
  // a mode (0 reach, 1 manipulate, 2 detach) trains that mode's policy alone: episodes start in
  // it and end when the oracle leaves it (a handoff to a higher rank counts as success).
  int single_mode = -1;
  double single_mode_joint_offset = 0;   // joint randomisation at reset in manipulate and detach (rad)
  float single_mode_position_offset = 0; // base position relative to object and target, U(-a, a) per axis (m)
  float single_mode_yaw_offset = 0;      // base yaw relative to the task heading, U(-a, a) (rad)

  // Reads and checks the config; `robot` must have a [robots.<robot>] section.
  static LocoManipulationSettings from_config(const Config& c);
};

// The tasks built on the loco-manipulation oracle.
bool is_loco_manipulation_task(const std::string& task);

}  // namespace ogmp::tasks
