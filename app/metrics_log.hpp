#pragma once
// metrics.csv: one row per iteration, every episode metric and reward term by name, the PPO
// statistics and where the iteration's time went. Written by MetricsLog, read back by
// report::read_metrics_csv (learning curves, `ogmp plot`, `ogmp compare`).
#include <filesystem>
#include <fstream>
#include <string>

#include "rl/runner.hpp"

namespace ogmp::app {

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
  void keep_rows_up_to(const std::filesystem::path& file, const std::string& header,
                       int iteration_limit);
  void check_written();

  std::filesystem::path file_;
  std::ofstream out_;
  int dropped_ = 0;
};

}  // namespace ogmp::app
