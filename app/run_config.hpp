#pragma once
// Builds the resolved configuration of a run from the task defaults, --config, --set and the
// shortcut flags (--envs, --seed, ...), in that order; later sources win.
#include <optional>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace ogmp::app {

struct ConfigSources {
  std::string task;
  std::string config_file;
  std::vector<std::string> sets;
  // Shortcut flags: (config key, value, flag as typed) applied last.
  std::vector<std::pair<std::string, std::string>> shortcuts;  // key, "--flag value"
  std::vector<std::string> shortcut_values;
};

Config resolve_config(const ConfigSources& sources);
// A run directory's config.toml read against its task's defaults (so the schema still applies).
Config load_run_config(const std::string& run_dir);
// A configuration stored as text (a checkpoint's), read the same way; `origin` names it in
// messages.
Config load_stored_config(const std::string& toml, const std::string& origin);
// What an external policy (`--policy FILE.onnx --task T [--robot R] [--set k=v ...]`) runs on:
// the task's defaults, the overrides, then the robot (empty: the task's default robot).
Config task_config(const std::string& task, const std::string& robot,
                   const std::vector<std::string>& sets);

}  // namespace ogmp::app
