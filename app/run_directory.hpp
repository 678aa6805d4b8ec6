#pragma once
// How a training run starts, and its directory. Three ways:
//  - a new run: the task defaults, then --config, --set and the shortcut flags (--envs, ...);
//  - a resumed run (--resume DIR): exactly as configured, only the iteration count and the
//    threads may change; it continues from DIR's latest checkpoint;
//  - a new run initialised from another run (--init-from DIR, fine-tuning): DIR's config, then
//    --config and --set; whatever decides the checkpoint's shapes and random streams (task,
//    robot, env count, seed) stays DIR's.
// A run directory holds config.toml (the resolved configuration), metrics.csv and checkpoints/.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/dir_lock.hpp"

namespace ogmp::app {

// What `ogmp train` was asked for; an empty string is a flag not given.
struct RunRequest {
  std::string task;
  bool task_given = false;  // --task was on the command line (its default cannot tell)
  std::string out, config_file, resume, init_from;
  std::vector<std::string> sets;
  std::string robot, envs, threads, iterations, seed;
};

enum class RunStart { kNew, kResume, kInitFrom };

struct RunSetup {
  RunStart start = RunStart::kNew;
  Config config;                 // resolved; kInitFrom: train.init_from names the source run
  std::filesystem::path dir;     // where the run is written
  std::filesystem::path source;  // kInitFrom: the run it starts from
};

// Resolves the configuration and the directory, and refuses a request that mixes the three
// ways (ogmp::Error saying which flags to drop). Writes nothing.
RunSetup plan_run(const RunRequest& request);
// runs/<task>[-<robot>]/<UTC time>.
std::filesystem::path default_run_dir(const Config& config);
// A new run's directory: refuses one that already holds a run (its config.toml), then creates
// checkpoints/, locks the directory and writes config.toml. The lock holds while the returned
// object lives.
std::unique_ptr<DirLock> create_run_directory(const std::filesystem::path& dir,
                                              const Config& config);

}  // namespace ogmp::app
