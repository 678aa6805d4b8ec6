// `ogmp compare RUN... --at 4e6,8e6`: several runs' training metrics at equal budgets, as a
// Markdown table (and CSV with --csv). At each budget every run contributes the row nearest to
// it, averaged with the rows before it over --window iterations, because single iterations are
// noisy (a few dozen finished episodes each). Reads each run's metrics.csv; the same numbers the
// learning curves of `ogmp plot` draw, put side by side.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/files.hpp"
#include "report/run_comparison.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

struct CompareFlags {
  std::vector<std::string> runs;
  std::vector<double> at;  // empty: the last budget every run reached
  std::string x = "env_steps";
  int window = 20;
  std::vector<std::string> metrics;  // empty: mean_return, mean_length and every episode/* column
  std::string csv;
};

void compare(const CompareFlags& f) {
  const report::Comparison c = report::compare_runs({f.runs, f.at, f.x, f.window, f.metrics});
  std::printf("Means over the last %d iterations up to the row nearest each %s:\n\n%s", f.window,
              f.x.c_str(), c.markdown.c_str());
  if (!f.csv.empty()) {
    write_file_atomic(f.csv, c.csv);
    std::printf("\nWrote %s\n", f.csv.c_str());
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto flags = std::make_shared<CompareFlags>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Several runs' training metrics at equal budgets (Markdown table, CSV)");
  cmd->add_option("runs", flags->runs, "Run directories, each with a metrics.csv")->required();
  cmd->add_option("--at", flags->at,
                  "Budgets to compare at, in --x units, matched within 1 % (default: the last one "
                  "all runs reached)")
      ->delimiter(',');
  cmd->add_option("--x", flags->x, "Column the budgets are in: env_steps or iteration")
      ->capture_default_str();
  cmd->add_option("--window", flags->window, "Iterations averaged, ending at the budget's row")
      ->capture_default_str();
  cmd->add_option("--metrics", flags->metrics,
                  "Columns to compare (default: mean_return, mean_length, episode/*)")
      ->delimiter(',');
  cmd->add_option("--csv", flags->csv, "Also write the table as CSV to this file");
  cmd->callback([flags] { compare(*flags); });
}

}  // namespace ogmp::tools
