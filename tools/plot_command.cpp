// `ogmp plot RUN... --out FILE.svg`: the learning curves of several runs on shared axes, one
// panel per metric and one line per run (e.g. a run with and without the preference term, or
// two action parametrisations), against env steps or iterations. Reads each run's metrics.csv.
// With --transitions: the runs' mode-transition matrices side by side on one colour scale,
// from each run's eval.json (or the eval JSON file named instead of the run).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/files.hpp"
#include "report/run_plots.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

struct PlotFlags {
  std::vector<std::string> runs;
  std::string out, x = "env_steps", title;  // title "": one that names what is plotted
  std::vector<std::string> metrics;  // empty: mean_return, mean_length and every episode/* column
  bool transitions = false;
};

void plot(const PlotFlags& f) {
  if (f.runs.empty()) throw Error("plot: name at least one run directory");
  if (f.out.empty()) throw Error("plot: --out FILE.svg is required");
  if (f.transitions) {
    write_file_atomic(f.out, report::transitions_of_runs_svg(f.runs, f.title));
    std::printf("Wrote %s: the transition matrices of %zu runs\n", f.out.c_str(), f.runs.size());
    return;
  }
  const report::RunsFigure figure =
      report::learning_curves_of_runs(f.runs, f.x, f.metrics, f.title);
  write_file_atomic(f.out, figure.svg);
  std::printf("Wrote %s: %zu runs, %zu panels against %s\n", f.out.c_str(), f.runs.size(),
              figure.panels, f.x.c_str());
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto flags = std::make_shared<PlotFlags>();
  CLI::App* cmd =
      app.add_subcommand("plot", "Learning curves of several runs on shared axes (SVG)");
  cmd->add_option("runs", flags->runs,
                  "Run directories (each with a metrics.csv; with --transitions, an eval.json or "
                  "the file itself)")
      ->required();
  cmd->add_option("--out", flags->out, "SVG file to write")->required();
  cmd->add_option("--x", flags->x, "Column for the x axis: env_steps or iteration")
      ->capture_default_str();
  cmd->add_option("--metrics", flags->metrics,
                  "Columns to plot, one panel each (default: mean_return, mean_length, episode/*)")
      ->delimiter(',');
  cmd->add_option("--title", flags->title,
                  "Plot title (default: Learning curves, or Mode-transition probabilities)");
  cmd->add_flag(
      "--transitions", flags->transitions,
      "Plot the runs' mode-transition matrices side by side instead (from each eval.json)");
  cmd->callback([flags] { plot(*flags); });
}

}  // namespace ogmp::tools
