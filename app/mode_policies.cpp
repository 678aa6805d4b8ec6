#include "app/mode_policies.hpp"

#include <algorithm>

#include "app/run_config.hpp"
#include "common/error.hpp"
#include "rl/policy.hpp"
#include "tasks/task_factory.hpp"

namespace fs = std::filesystem;

namespace ogmp::app {
namespace {

constexpr const char* kFileName = "mode_policies.toml";

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::vector<std::pair<std::string, fs::path>> parse_mode_policy_flags(
    const std::vector<std::string>& flags) {
  std::vector<std::pair<std::string, fs::path>> out;
  for (const std::string& f : flags) {
    const auto eq = f.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == f.size()) {
      throw Error("--mode-policies: '" + f + "' is not MODE=RUN_DIR (e.g. reach=results/mp-reach)");
    }
    out.emplace_back(f.substr(0, eq), fs::path(f.substr(eq + 1)));
  }
  return out;
}

ModePolicies resolve_mode_policies(const std::vector<std::pair<std::string, fs::path>>& pairs) {
  if (pairs.empty()) throw Error("multi-policy evaluation: no mode policies given");
  ModePolicies mp;
  const fs::path& first = pairs.front().second;
  const Config first_config = load_run_config(first.string());
  const std::string task = first_config.string("task");
  const std::string robot = first_config.has("robot") ? first_config.string("robot") : "";
  if (!first_config.has("env.single_mode")) {
    throw Error("multi-policy evaluation: task '" + task + "' (run " + first.string() +
                ") has no modes to switch policies by");
  }
  // A run's config as the evaluation's: the whole task, every mode.
  auto evaluation_config = [](Config c) {
    c.set("env.single_mode=\"none\"", "multi-policy evaluation (every mode)");
    c.set("env.num_envs=1", "multi-policy evaluation");
    return c;
  };
  mp.config = evaluation_config(first_config);
  mp.modes = tasks::make_env(mp.config)->spec().mode_names;
  mp.runs.assign(mp.modes.size(), fs::path());
  for (const auto& [mode, run] : pairs) {
    const auto it = std::find(mp.modes.begin(), mp.modes.end(), mode);
    if (it == mp.modes.end()) {
      throw Error("multi-policy evaluation: task '" + task + "' has no mode '" + mode +
                  "' (modes: " + join(mp.modes) + ")");
    }
    const size_t k = static_cast<size_t>(it - mp.modes.begin());
    if (!mp.runs[k].empty())
      throw Error("multi-policy evaluation: mode '" + mode + "' is given twice");
    const Config c = load_run_config(run.string());
    const std::string run_robot = c.has("robot") ? c.string("robot") : "";
    if (c.string("task") != task || run_robot != robot) {
      throw Error("multi-policy evaluation: " + run.string() + " is a policy for " +
                  c.string("task") + " with " + run_robot + ", but " + first.string() + " is for " +
                  task + " with " + robot + "; every mode's policy must be of one task and robot");
    }
    if (c.string("env.single_mode") != mode) {
      throw Error("multi-policy evaluation: " + run.string() +
                  " was trained with env.single_mode = \"" + c.string("env.single_mode") +
                  "\", not for mode '" + mode + "'");
    }
    mp.runs[k] = run;
  }
  for (size_t k = 0; k < mp.modes.size(); ++k) {
    if (mp.runs[k].empty()) {
      throw Error("multi-policy evaluation: no policy for mode '" + mp.modes[k] +
                  "' (every mode needs one: " + join(mp.modes) + ")");
    }
  }
  // The evaluation's settings (physics included) are those of the task's first mode's run, not
  // of whichever run was named first: the same whatever order the flags or the file list them.
  if (mp.runs.front() != first)
    mp.config = evaluation_config(load_run_config(mp.runs.front().string()));
  return mp;
}

bool is_mode_policies_dir(const fs::path& dir) {
  return fs::is_regular_file(dir / kFileName);
}

ModePolicies read_mode_policies_dir(const fs::path& dir) {
  const fs::path file = dir / kFileName;
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw Error("'" + file.string() + "': " + std::string(e.description()));
  }
  const toml::table* policies = t["policies"].as_table();
  if (!policies)
    throw Error("'" + file.string() + "' has no [policies] table (mode = \"run directory\")");
  std::vector<std::pair<std::string, fs::path>> pairs;
  for (const auto& [mode, value] : *policies) {
    const auto path = value.value<std::string>();
    if (!path)
      throw Error("'" + file.string() + "': policies." + std::string(mode.str()) +
                  " must be a string (a run directory)");
    pairs.emplace_back(std::string(mode.str()), dir / *path);
  }
  return resolve_mode_policies(pairs);
}

std::unique_ptr<rl::ModeSwitchedPolicy> load_mode_policies(const ModePolicies& mp) {
  std::vector<std::unique_ptr<rl::Policy>> policies;
  for (const fs::path& run : mp.runs)
    policies.push_back(std::make_unique<rl::Policy>(rl::latest_checkpoint(run)));
  return std::make_unique<rl::ModeSwitchedPolicy>(std::move(policies));
}

}  // namespace ogmp::app
