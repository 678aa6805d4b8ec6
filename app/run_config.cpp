#include "app/run_config.hpp"

#include <filesystem>

#include "app/earlier_defaults.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::app {

Config resolve_config(const ConfigSources& src) {
  Config c = tasks::load_task_config(src.task);
  if (!src.config_file.empty()) {
    c.overlay_file(src.config_file);
    if (c.string("task") != src.task) {
      throw Error(src.config_file + ": sets task '" + c.string("task") +
                  "' but the run is for task '" + src.task + "' (pass --task " + c.string("task") +
                  ")");
    }
  }
  for (const auto& s : src.sets) {
    c.set(s);
    if (s.rfind("task=", 0) == 0)
      throw Error("--set " + s + ": choose the task with --task, not --set");
  }
  for (size_t i = 0; i < src.shortcuts.size(); ++i) {
    const auto& [key, flag] = src.shortcuts[i];
    c.set(key + "=" + src.shortcut_values[i], flag);
  }
  return c;
}

Config load_run_config(const std::string& run_dir) {
  const std::filesystem::path file = std::filesystem::path(run_dir) / "config.toml";
  if (!std::filesystem::exists(file)) {
    throw Error("'" + run_dir + "' is not a run directory (no config.toml in it)");
  }
  const Config stored = Config::from_file(file);
  const std::string task = stored.string("task");
  Config c = tasks::load_task_config(task);
  apply_earlier_defaults(stored, c);
  c.overlay_file(file);
  return c;
}

Config load_stored_config(const std::string& toml, const std::string& origin) {
  const Config stored = Config::from_string(toml, origin);
  Config c = tasks::load_task_config(stored.string("task"));
  apply_earlier_defaults(stored, c);
  c.overlay_string(toml, origin);
  return c;
}

Config task_config(const std::string& task, const std::string& robot,
                   const std::vector<std::string>& sets) {
  ConfigSources src;
  src.task = task;
  src.sets = sets;
  if (!robot.empty()) {
    src.shortcuts.emplace_back("robot", "--robot " + robot);
    src.shortcut_values.push_back(robot);
  }
  return resolve_config(src);
}

}  // namespace ogmp::app
