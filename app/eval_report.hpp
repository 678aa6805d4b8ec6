#pragma once
// Evaluates a policy on a task and reports it: a table on stdout and a JSON document.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

// How often each actuator's PD torque was clipped to its motor's limit (loco-manipulation tasks,
// Bullet or MuJoCo): over the control steps of the evaluated episodes, the share whose last
// substep clipped it. A joint at its limit most of the time cannot follow its target however
// stiff its gains. The step that ends an episode is left out (the env has reset by then).
struct ActuatorLimits {
  std::vector<std::string> joints;  // the robot's actuated joints; empty for other tasks
  std::vector<long long> at_limit;  // per joint: steps counted with the torque clipped
  long long steps = 0;              // control steps counted (env steps)
  double share(size_t joint) const;
};
// The joints at their limit in at least 1 % of the steps, most often first ("" if none).
void print_actuator_limits(const ActuatorLimits& limits);
// {joint: share} for every joint.
nlohmann::json actuator_limits_json(const ActuatorLimits& limits);

// Runs the evaluation (envs = episodes, reference terminations off).
// `plots_dir` non-empty: also writes the evaluation's plots there. `contacts` non-null: set to
// the ogmp contact solver's counters over the whole evaluation (zero under Bullet's solver or
// another engine), e.g. how many manifold points the contact reduction left out. `limits`
// non-null: set to how often each actuator was at its torque limit.
rl::EvalResult run_evaluation(const Config& config, rl::Controller& controller,
                              const EvalRequest& request,
                              const std::filesystem::path& plots_dir = {},
                              engine::SharedSolverCounters* contacts = nullptr,
                              ActuatorLimits* limits = nullptr);
rl::EvalResult run_evaluation(const Config& config, rl::InferencePolicy& policy,
                              const EvalRequest& request,
                              const std::filesystem::path& plots_dir = {},
                              engine::SharedSolverCounters* contacts = nullptr,
                              ActuatorLimits* limits = nullptr);
// JSON keys: episodes, success_rate (and <metric>_rate for every 0/1 metric), mean_return,
// mean_length, metrics, modes, transition_matrix (probabilities), transition_counts,
// mode_entries (per mode: episodes that entered it, mean first step, mean steps after, episodes
// that ended in it) and per_episode (env, length, return, every metric, first_step_in_mode,
// final_mode).
nlohmann::json eval_json(const rl::EvalResult& r, const std::string& task, uint64_t seed);
// The human-readable table and transition matrix.
void print_eval_table(const rl::EvalResult& r, const std::string& task, uint64_t seed);

}  // namespace ogmp::app
