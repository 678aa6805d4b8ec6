#pragma once
// Evaluates a policy on a task and reports it: a table on stdout and a JSON document.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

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

// Runs the evaluation (envs = episodes, reference terminations off).
// `plots_dir` non-empty: also writes the evaluation's plots there. `contacts` non-null: set to
// the ogmp contact solver's counters over the whole evaluation (zero under Bullet's solver or
// another engine), e.g. how many manifold points the contact reduction left out.
rl::EvalResult run_evaluation(const Config& config, rl::Controller& controller,
                              const EvalRequest& request,
                              const std::filesystem::path& plots_dir = {},
                              engine::SharedSolverCounters* contacts = nullptr);
rl::EvalResult run_evaluation(const Config& config, rl::InferencePolicy& policy,
                              const EvalRequest& request,
                              const std::filesystem::path& plots_dir = {},
                              engine::SharedSolverCounters* contacts = nullptr);
// JSON keys: episodes, success_rate (and <metric>_rate for every 0/1 metric), mean_return,
// mean_length, metrics, modes, transition_matrix (probabilities), transition_counts,
// mode_entries (per mode: episodes that entered it, mean first step, mean steps after, episodes
// that ended in it) and per_episode (env, length, return, every metric, first_step_in_mode,
// final_mode).
nlohmann::json eval_json(const rl::EvalResult& r, const std::string& task, uint64_t seed);
// The human-readable table and transition matrix.
void print_eval_table(const rl::EvalResult& r, const std::string& task, uint64_t seed);

}  // namespace ogmp::app
