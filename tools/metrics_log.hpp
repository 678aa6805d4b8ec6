#pragma once
// metrics.csv: one row per iteration, every episode metric and reward term by name, the PPO
// statistics and where the iteration's time went. Written by MetricsLog, read back by
// read_metrics_csv (learning curves, `ogmp plot`).
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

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

// metrics.csv as columns, one value per iteration each, names in the header's order.
struct MetricColumns {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> values;
  bool has(const std::string& name) const { return values.count(name) != 0; }
  const std::vector<double>& at(const std::string& name) const { return values.at(name); }
};
// A missing file or a malformed row throws ogmp::Error naming the file and line.
MetricColumns read_metrics_csv(const std::filesystem::path& file);

}  // namespace ogmp::tools
