#pragma once
// Evaluates a policy on a task and reports it: a table on stdout and a JSON document.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/mode_motion.hpp"
#include "common/config.hpp"
#include "engine/contact_solver.hpp"
#include "rl/evaluation.hpp"

namespace ogmp::app {

struct EvalRequest {
  int episodes = 0;
  uint64_t seed = 0;
  std::string physics = "bullet";  // what steps the worlds (app/physics_choice.hpp)
};
// The run's [eval] section: eval.episodes and eval.seed.
EvalRequest eval_request_from(const Config& config);

// Per actuator over the control steps of the evaluated episodes (loco-manipulation tasks, Bullet
// or MuJoCo): the share whose last substep clipped its PD torque to the motor's limit (a joint at
// its limit most of the time cannot follow its target however stiff its gains), and its mean
// period-two chatter (engine/joint_chatter.hpp: rad/s of velocity flipping sign every substep,
// the mark of explicit PD past its bound). The step that ends an episode is left out (the env
// has reset by then).
struct ActuatorStats {
  std::vector<std::string> joints;  // the robot's actuated joints; empty for other tasks
  std::vector<long long> at_limit;  // per joint: steps counted with the torque clipped
  std::vector<double> chatter_sum;  // per joint: the steps' chatter, summed (rad/s)
  long long steps = 0;              // control steps counted (env steps)
  double share(size_t joint) const;
  double chatter(size_t joint) const;  // mean over the steps (rad/s)
};
// The joints at their limit in at least 1 % of the steps or chattering at 1 rad/s or more, most
// often at the limit first (nothing if none).
void print_actuator_stats(const ActuatorStats& stats);
// {joint_at_limit_share: {joint: share}, joint_chatter: {joint: rad/s}} over every joint.
nlohmann::json actuator_stats_json(const ActuatorStats& stats);

// Runs the evaluation (envs = episodes, reference terminations off).
// `plots_dir` non-empty: also writes the evaluation's plots there. `contacts` non-null: set to
// the ogmp contact solver's counters over the whole evaluation (zero under Bullet's solver or
// another engine), e.g. how many manifold points the contact reduction left out. `limits`
// non-null: set to how often each actuator was at its torque limit. `motion` non-null: set to
// the base's and the object's speeds in each mode (app/mode_motion.hpp).
rl::EvalResult run_evaluation(const Config& config, rl::Controller& controller,
                              const EvalRequest& request,
                              const std::filesystem::path& plots_dir = {},
                              engine::SharedSolverCounters* contacts = nullptr,
                              ActuatorStats* limits = nullptr, ModeMotion* motion = nullptr);
rl::EvalResult run_evaluation(const Config& config, rl::InferencePolicy& policy,
                              const EvalRequest& request,
                              const std::filesystem::path& plots_dir = {},
                              engine::SharedSolverCounters* contacts = nullptr,
                              ActuatorStats* limits = nullptr, ModeMotion* motion = nullptr);
// JSON keys: episodes, success_rate (and <metric>_rate for every 0/1 metric), mean_return,
// mean_length, metrics, modes, transition_matrix (probabilities), transition_counts,
// mode_entries (per mode: episodes that entered it, mean first step, mean steps after, episodes
// that ended in it), by_object_start_bearing (tasks with an object: app/object_bearing.hpp) and
// per_episode (env, length, return, every metric, first_step_in_mode, final_mode,
// object_start_bearing_deg).
nlohmann::json eval_json(const rl::EvalResult& r, const std::string& task, uint64_t seed);
// The human-readable table and transition matrix.
void print_eval_table(const rl::EvalResult& r, const std::string& task, uint64_t seed);

}  // namespace ogmp::app
