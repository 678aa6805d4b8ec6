#pragma once
// metrics.csv: one row per iteration, every episode metric and reward term by name, the PPO
// statistics and where the iteration's time went. Written by MetricsLog, read back by
// report::read_metrics_csv (learning curves, `ogmp plot`, `ogmp compare`).
//
// The log holds the file's whole text in memory (a few MB for a long run) and checks before each
// row that the file on disk is still the one it wrote: another program that replaced it (a
// `git stash` or `checkout` in the run's tree) or cut it would otherwise leave the rows going
// to the unlinked file, or into the middle of someone else's. Then it warns once per event and
// writes its own text back, so no row is lost.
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
  // Times the file was found replaced, removed or changed and written back.
  int restored_count() const { return restored_; }

 private:
  void keep_rows_up_to(const std::filesystem::path& file, const std::string& header,
                       int iteration_limit);
  void check_written();
  bool file_is_ours() const;
  void restore();
  void remember_file();

  std::filesystem::path file_;
  std::ofstream out_;
  std::string text_;  // everything the file should hold
  unsigned long long inode_ = 0, device_ = 0;
  int dropped_ = 0, restored_ = 0;
};

}  // namespace ogmp::app
