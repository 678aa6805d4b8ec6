#pragma once
// The multi-policy baseline at evaluation: one trained run per oracle mode (each trained with
// env.single_mode = that mode), switched by the oracle. Named on the command line
// (`ogmp eval --mode-policies reach=DIR,manipulate=DIR,detach=DIR`) or kept as a directory
// holding `mode_policies.toml`, so that `ogmp eval --run DIR` re-evaluates it like any run:
//
//   [policies]                 # paths relative to this file's directory
//   reach = "../soccer-kick-berkeley_humanoid-mp-reach"
//   manipulate = "../soccer-kick-berkeley_humanoid-mp-manipulate"
//   detach = "../soccer-kick-berkeley_humanoid-mp-detach"
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/config.hpp"
#include "rl/mode_switched_policy.hpp"

namespace ogmp::app {

struct ModePolicies {
  Config config;  // the evaluation's: the first mode's run's config (physics included), every mode
  std::vector<std::filesystem::path> runs;  // per oracle mode, in the task's mode order
  std::vector<std::string> modes;           // the task's mode names
};

// From "mode=run" pairs. Every mode of the task needs exactly one run; all runs must be of one
// task and robot, each trained for its own mode.
ModePolicies resolve_mode_policies(
    const std::vector<std::pair<std::string, std::filesystem::path>>& pairs);
// Parses "mode=DIR" assignments (the --mode-policies flag).
std::vector<std::pair<std::string, std::filesystem::path>> parse_mode_policy_flags(
    const std::vector<std::string>& flags);
// Reads DIR/mode_policies.toml; true if DIR holds one.
bool is_mode_policies_dir(const std::filesystem::path& dir);
ModePolicies read_mode_policies_dir(const std::filesystem::path& dir);
// Each run's latest checkpoint as a policy, switched by mode.
std::unique_ptr<rl::ModeSwitchedPolicy> load_mode_policies(const ModePolicies& mp);

}  // namespace ogmp::app
