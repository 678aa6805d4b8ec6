#pragma once
// Everything a loco-manipulation task reads from assets/tasks/<task>.toml: shared sections
// ([env], [oracle], [reward], [termination], [success]) plus the chosen robot's section
// ([robots.<robot>]: speed, episode length, start and target distances, object, ...).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "engine/contact_solver_kind.hpp"
#include "engine/scene.hpp"
#include "oracle/reach_manipulate_detach.hpp"
#include "tasks/loco_manipulation/episode_success.hpp"
#include "tasks/loco_manipulation/loco_manipulation_terms.hpp"

namespace ogmp::tasks {

// Every value comes from the task's TOML (assets/tasks/loco_manipulation.toml and the task's
// file on top of it); the defaults live there only.
struct LocoManipulationSettings {
  std::string task, robot, object, terrain;
  std::string actuators;  // the robot's actuator profile (engine::load_robot)
  int num_envs{};
  int first_env = 0;  // global index of env 0 (data-parallel ranks), not a config key
  double physics_dt{};
  int decimation{};
  engine::ContactSolverKind contact_solver =
      engine::ContactSolverKind::kShared;     // env.contact_solver
  int solver_iterations = 10;                 // env.solver_iterations: PGS iterations
  engine::SharedSolverOptions shared_solver;  // env.contact_reduction
  bool link_damping = true;                   // env.link_damping: the robot file's body damping
  int max_episode_steps{};
  float heading_min{}, heading_max{};  // rad, drawn per episode
  float object_start{};                // object distance along the heading (m)
  float target_distance{};             // target distance along the heading (m)
  float object_spawn_height{};         // object z at reset (m)
  float action_scale{};
  bool action_offset_default{};
  double train_joint_offset{}, eval_joint_offset{};
  bool eval_rho_terminations{};  // eval.rho_terminations: the rho bounds also end evaluations
  bool random_initial_episode_length{};
  bool regularize{};
  bool free_yaw_in_detach{};  // box: the orientation reward ignores yaw in detach
  float fall_height{};
  float proximity_radius{};
  oracle::RmdParams oracle;
  // [reward] in loco_manipulation::kRewardTerms order; the regularisation terms' weights are
  // already multiplied by 0 where the robot's section says regularize = false.
  std::array<float, loco_manipulation::kRewardTerms.size()> weights{};
  Eigen::Vector3f base_rho = Eigen::Vector3f::Zero();         // 0 = axis unchecked
  Eigen::Vector3f base_rho_detach = Eigen::Vector3f::Zero();  // in detach (default: base_rho)
  Eigen::Vector2f object_rho = Eigen::Vector2f::Zero();       // checked in detach only
  SuccessCriteria success;  // [success], with the oracle's detach threshold as the target region
  // The multi-policy baseline (docs/multi-policy.md): -1 trains the single multi-mode policy;
  // a mode (0 reach, 1 manipulate, 2 detach) trains that mode's policy alone: episodes start in
  // it and end when the oracle leaves it (a handoff to a higher rank counts as success).
  int single_mode = -1;
  double single_mode_joint_offset =
      0;  // joint randomisation at reset in manipulate and detach (rad)
  float single_mode_position_offset =
      0;  // base position relative to object and target, U(-a, a) per axis (m)
  float single_mode_yaw_offset = 0;  // base yaw relative to the task heading, U(-a, a) (rad)
  // Manipulate's episodes start with the base moving toward the target at U(lo, hi) times the
  // oracle's reference speed, as a handoff from reach leaves it (0, 0: at rest).
  Eigen::Vector2f single_mode_base_speed = Eigen::Vector2f::Zero();
  // Detach's the same, along the task heading, as a robot arriving on the target dribbling
  // (0, 0: at rest, as runs recorded before the key trained).
  Eigen::Vector2f single_mode_detach_base_speed = Eigen::Vector2f::Zero();

  // Reads and checks the config; `robot` must have a [robots.<robot>] section.
  static LocoManipulationSettings from_config(const Config& c);
};

// A task config's physics clock ([env] physics_dt and decimation, checked as from_config checks
// them) on `scene`: how a pool built outside a task (a benchmark) runs at the clock training runs
// at. `config` is e.g. load_task_config("soccer-kick").
engine::SceneSpec at_physics_clock(engine::SceneSpec scene, const Config& config);

// The actuator profile a config's robot runs with: env.actuators, except that with
// env.damping_below_bound = false (what runs recorded before that key meant) the "default" gains
// of a robot whose file keeps its earlier damping as [actuator_profiles.unbounded_damping] (G1
// and H1, whose damping was cut below the explicit-PD bound on 22 December 2026,
// engine/pd_stability.hpp) are those earlier ones.
std::string actuator_profile(const Config& config, const std::string& robot);

// The tasks built on the loco-manipulation oracle.
bool is_loco_manipulation_task(const std::string& task);

}  // namespace ogmp::tasks
