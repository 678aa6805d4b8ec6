#pragma once
// metrics.csv: one row per iteration, every episode metric and reward term by name, the PPO
// statistics and where the iteration's time went.
#include <filesystem>
#include <fstream>

#include "rl/runner.hpp"

namespace ogmp::tools {

class MetricsLog {
 public:
  // append = true keeps existing rows (resume) and writes no header.
  MetricsLog(const std::filesystem::path& file, const rl::EnvSpec& spec, bool append);
  void append(const rl::IterationLog& log);

 private:
  std::ofstream out_;
};

}  // namespace ogmp::tools
