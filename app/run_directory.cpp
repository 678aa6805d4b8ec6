#include "app/run_directory.hpp"

#include <ctime>

#include "app/run_config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"

namespace fs = std::filesystem;

namespace ogmp::app {
namespace {

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d-%H%M%S", std::gmtime(&now));
  return buf;
}

// --iterations and --threads: the two flags every way of starting accepts.
void set_iterations_and_threads(Config& config, const RunRequest& r) {
  if (!r.iterations.empty())
    config.set("train.iterations=" + r.iterations, "--iterations " + r.iterations);
  if (!r.threads.empty()) config.set("train.threads=" + r.threads, "--threads " + r.threads);
}

Config resume_config(const RunRequest& r) {
  if (r.task_given || !r.config_file.empty() || !r.sets.empty() || !r.envs.empty() ||
      !r.seed.empty() || !r.robot.empty()) {
    throw Error(
        "--resume continues a run exactly as configured; only --iterations and --threads may "
        "change");
  }
  Config config = load_run_config(r.resume);
  set_iterations_and_threads(config, r);
  return config;
}

Config init_from_config(const RunRequest& r) {
  if (!r.envs.empty() || !r.seed.empty() || !r.robot.empty() || r.task_given) {
    throw Error(
        "--init-from keeps the source run's task, robot, env count and seed; change other keys "
        "with --set");
  }
  Config config = load_run_config(r.init_from);
  const Config source = config;
  if (!r.config_file.empty()) config.overlay_file(r.config_file);
  for (const std::string& s : r.sets) config.set(s);
  for (const char* key : {"task", "robot", "env.num_envs", "train.seed"}) {
    if (source.has(key) && config.value_text(key) != source.value_text(key)) {
      throw Error(std::string("--init-from ") + r.init_from + ": '" + key +
                  "' must stay the source run's (" + source.value_text(key) +
                  "); the checkpoint's shapes and random streams depend on it");
    }
  }
  config.set("train.init_from=\"" + r.init_from + "\"", "--init-from " + r.init_from);
  set_iterations_and_threads(config, r);
  return config;
}

Config new_run_config(const RunRequest& r) {
  ConfigSources src;
  src.task = r.task;
  src.config_file = r.config_file;
  src.sets = r.sets;
  auto shortcut = [&](const std::string& key, const std::string& flag, const std::string& value) {
    if (value.empty()) return;
    src.shortcuts.emplace_back(key, flag + " " + value);
    src.shortcut_values.push_back(value);
  };
  shortcut("robot", "--robot", r.robot);
  shortcut("env.num_envs", "--envs", r.envs);
  shortcut("train.threads", "--threads", r.threads);
  shortcut("train.iterations", "--iterations", r.iterations);
  shortcut("train.seed", "--seed", r.seed);
  Config config = resolve_config(src);
  if (!config.string("train.init_from").empty()) {
    throw Error("train.init_from is recorded by --init-from; pass --init-from " +
                config.string("train.init_from") + " to start from that run");
  }
  return config;
}

}  // namespace

RunSetup plan_run(const RunRequest& r) {
  if (!r.resume.empty() && !r.init_from.empty()) {
    throw Error("--init-from starts a new run and --resume continues one; pass only one");
  }
  RunSetup s;
  if (!r.resume.empty()) {
    s.start = RunStart::kResume;
    s.config = resume_config(r);
    s.dir = r.resume;
    return s;
  }
  if (!r.init_from.empty()) {
    s.start = RunStart::kInitFrom;
    s.config = init_from_config(r);
    s.source = r.init_from;
  } else {
    s.start = RunStart::kNew;
    s.config = new_run_config(r);
  }
  s.dir = r.out.empty() ? default_run_dir(s.config) : fs::path(r.out);
  return s;
}

fs::path default_run_dir(const Config& config) {
  const std::string task = config.string("task");
  const std::string name = config.has("robot") ? task + "-" + config.string("robot") : task;
  return fs::path("runs") / name / timestamp();
}

std::unique_ptr<DirLock> create_run_directory(const fs::path& dir, const Config& config) {
  if (fs::exists(dir / "config.toml")) {
    throw Error("'" + dir.string() + "' already holds a run; pass --resume " + dir.string() +
                " to continue it or choose another --out");
  }
  fs::create_directories(dir / "checkpoints");
  auto lock = std::make_unique<DirLock>(dir, "train in");
  write_file_atomic(dir / "config.toml", config.to_toml());
  return lock;
}

}  // namespace ogmp::app
