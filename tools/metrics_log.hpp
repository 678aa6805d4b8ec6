#pragma once
// metrics.csv: one row per iteration, every episode metric and reward term by name, the PPO
// statistics and where the iteration's time went. Written by MetricsLog, read back by
// read_metrics_csv (learning curves, `ogmp plot`, `ogmp compare`).
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "rl/runner.hpp"

namespace ogmp::tools {

class MetricsLog {
 public:
  // A new file (resumed_at < 0), or a resumed run's file: its rows up to the checkpoint's
  // iteration `resumed_at` are kept and later ones dropped (a run stopped between checkpoints
  // trains those iterations again), after checking that the header is the one this run writes.
  MetricsLog(const std::filesystem::path& file, const rl::EnvSpec& spec, int resumed_at);
  // Rows dropped when resuming.
  int dropped_rows() const { return dropped_; }
  void append(const rl::IterationLog& log);

 private:
  void keep_rows_up_to(const std::filesystem::path& file, const std::string& header, int iteration_limit);

  void check_written();

  std::ofstream out_;
  std::filesystem::path file_;
  int dropped_ = 0;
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
// A run directory's metrics.csv for the verbs that read several runs: it must have the column
// `x` of their x axis; errors start with `verb`.
MetricColumns read_run_metrics(const std::string& run, const std::string& x, const std::string& verb);
// The columns shown when none are named: mean_return, mean_length and every episode/* metric.
std::vector<std::string> default_metric_columns(const MetricColumns& data);

}  // namespace ogmp::tools
