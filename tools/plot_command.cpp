// `ogmp plot RUN... --out FILE.svg`: the learning curves of several runs on shared axes, one
// panel per metric and one line per run (e.g. a run with and without the preference term, or
// two action parametrisations), against env steps or iterations. Reads each run's metrics.csv.
// With --transitions: the runs' mode-transition matrices side by side on one colour scale,
// from each run's eval.json (or the eval JSON file named instead of the run).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/files.hpp"
#include "tools/commands.hpp"
#include "tools/metrics_log.hpp"
#include "tools/svg_plot.hpp"

namespace fs = std::filesystem;

namespace ogmp::tools {
namespace {

struct PlotFlags {
  std::vector<std::string> runs;
  std::string out, x = "env_steps", title;  // title "": one that names what is plotted
  std::vector<std::string> metrics;  // empty: mean_return, mean_length and every episode/* column
  bool transitions = false;
};

// A run's name in the legend: its directory name, or the whole path where two runs share it.
std::vector<std::string> legend_names(const std::vector<std::string>& runs) {
  std::vector<std::string> names;
  std::set<std::string> seen, repeated;
  for (const auto& r : runs) {
    const std::string n = fs::path(r).lexically_normal().filename().string();
    if (!seen.insert(n).second) repeated.insert(n);
    names.push_back(n);
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    if (repeated.count(names[i])) names[i] = runs[i];
  }
  return names;
}

// The transition matrix and mode names `ogmp eval` wrote, checked for shape and values.
HeatmapPanel read_transitions(const std::string& run, const std::string& name) {
  const fs::path file = fs::is_directory(run) ? fs::path(run) / "eval.json" : fs::path(run);
  if (!fs::exists(file)) {
    throw Error("plot: '" + file.string() + "' does not exist: evaluate the run first (ogmp eval --run " + run + ")");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw Error("plot: '" + file.string() + "' is not valid JSON: " + e.what());
  }
  const auto bad = [&](const std::string& what) { return Error("plot: '" + file.string() + "': " + what); };
  if (!j.is_object() || !j.contains("modes") || !j.contains("transition_matrix"))
    throw bad("no 'modes' and 'transition_matrix' (not an eval.json of `ogmp eval`)");
  HeatmapPanel panel{name, {}, {}};
  try {
    panel.labels = j["modes"].get<std::vector<std::string>>();
    const auto rows = j["transition_matrix"].get<std::vector<std::vector<double>>>();
    const auto n = static_cast<Eigen::Index>(panel.labels.size());
    if (n == 0 || static_cast<Eigen::Index>(rows.size()) != n) throw bad("transition_matrix must be one row per mode");
    panel.m.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (static_cast<Eigen::Index>(rows[size_t(i)].size()) != n)
        throw bad("transition_matrix row " + std::to_string(i) + " must have one entry per mode");
      for (Eigen::Index k = 0; k < n; ++k) {
        const double v = rows[size_t(i)][size_t(k)];
        if (!(v >= 0 && v <= 1)) throw bad("transition_matrix holds " + std::to_string(v) + ", not a probability");
        panel.m(i, k) = v;
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("modes must be strings and transition_matrix numbers: ") + e.what());
  }
  return panel;
}

void plot_transitions(const PlotFlags& f, const std::vector<std::string>& names) {
  std::vector<HeatmapPanel> panels;
  for (size_t r = 0; r < f.runs.size(); ++r) panels.push_back(read_transitions(f.runs[r], names[r]));
  const std::string title = f.title.empty() ? "Mode-transition probabilities" : f.title;
  write_file_atomic(f.out, heatmaps_svg(title, panels));
  std::printf("Wrote %s: the transition matrices of %zu runs\n", f.out.c_str(), f.runs.size());
}

void plot(const PlotFlags& f) {
  if (f.runs.empty()) throw Error("plot: name at least one run directory");
  if (f.out.empty()) throw Error("plot: --out FILE.svg is required");
  if (f.transitions) return plot_transitions(f, legend_names(f.runs));
  std::vector<MetricColumns> data;
  for (const auto& run : f.runs) data.push_back(read_run_metrics(run, f.x, "plot"));
  const std::vector<std::string> metrics = f.metrics.empty() ? default_metric_columns(data.front()) : f.metrics;
  const std::vector<std::string> names = legend_names(f.runs);
  std::vector<LinePanel> panels;
  for (const auto& metric : metrics) {
    LinePanel panel{metric, {}};
    for (size_t r = 0; r < data.size(); ++r) {
      if (data[r].has(metric)) panel.series.push_back({names[r], data[r].at(f.x), data[r].at(metric)});
    }
    if (panel.series.empty()) {
      std::string columns;
      for (const auto& c : data.front().names) columns += (columns.empty() ? "" : ", ") + c;
      throw Error("plot: no run has the metric '" + metric + "' (" + f.runs.front() + " has: " + columns + ")");
    }
    panels.push_back(std::move(panel));
  }
  write_file_atomic(f.out, line_plot_svg(f.title.empty() ? "Learning curves" : f.title, f.x, panels));
  std::printf("Wrote %s: %zu runs, %zu panels against %s\n", f.out.c_str(), f.runs.size(), panels.size(), f.x.c_str());
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto flags = std::make_shared<PlotFlags>();
  CLI::App* cmd = app.add_subcommand("plot", "Learning curves of several runs on shared axes (SVG)");
  cmd->add_option("runs", flags->runs,
                  "Run directories (each with a metrics.csv; with --transitions, an eval.json or the file itself)")
      ->required();
  cmd->add_option("--out", flags->out, "SVG file to write")->required();
  cmd->add_option("--x", flags->x, "Column for the x axis: env_steps or iteration")->capture_default_str();
  cmd->add_option("--metrics", flags->metrics,
                  "Columns to plot, one panel each (default: mean_return, mean_length, episode/*)")
      ->delimiter(',');
  cmd->add_option("--title", flags->title,
                  "Plot title (default: Learning curves, or Mode-transition probabilities)");
  cmd->add_flag("--transitions", flags->transitions,
                "Plot the runs' mode-transition matrices side by side instead (from each eval.json)");
  cmd->callback([flags] { plot(*flags); });
}

}  // namespace ogmp::tools
