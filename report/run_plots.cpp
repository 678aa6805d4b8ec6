#include "report/run_plots.hpp"

#include <nlohmann/json.hpp>
#include <set>

#include "common/error.hpp"
#include "common/files.hpp"
#include "report/metrics_csv.hpp"

namespace fs = std::filesystem;

namespace ogmp::report {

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
    throw Error("plot: '" + file.string() +
                "' does not exist: evaluate the run first (ogmp eval --run " + run + ")");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw Error("plot: '" + file.string() + "' is not valid JSON: " + e.what());
  }
  const auto bad = [&](const std::string& what) {
    return Error("plot: '" + file.string() + "': " + what);
  };
  if (!j.is_object() || !j.contains("modes") || !j.contains("transition_matrix"))
    throw bad("no 'modes' and 'transition_matrix' (not an eval.json of `ogmp eval`)");
  HeatmapPanel panel{name, {}, {}};
  try {
    panel.labels = j["modes"].get<std::vector<std::string>>();
    const auto rows = j["transition_matrix"].get<std::vector<std::vector<double>>>();
    const auto n = static_cast<Eigen::Index>(panel.labels.size());
    if (n == 0 || static_cast<Eigen::Index>(rows.size()) != n)
      throw bad("transition_matrix must be one row per mode");
    panel.m.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (static_cast<Eigen::Index>(rows[size_t(i)].size()) != n)
        throw bad("transition_matrix row " + std::to_string(i) + " must have one entry per mode");
      for (Eigen::Index k = 0; k < n; ++k) {
        const double v = rows[size_t(i)][size_t(k)];
        if (!(v >= 0 && v <= 1))
          throw bad("transition_matrix holds " + std::to_string(v) + ", not a probability");
        panel.m(i, k) = v;
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("modes must be strings and transition_matrix numbers: ") + e.what());
  }
  return panel;
}

RunsFigure learning_curves_of_runs(const std::vector<std::string>& runs, const std::string& x,
                                   const std::vector<std::string>& metric_names,
                                   const std::string& title) {
  if (runs.empty()) throw Error("plot: name at least one run directory");
  std::vector<MetricColumns> data;
  for (const auto& run : runs) data.push_back(read_run_metrics(run, x, "plot"));
  const std::vector<std::string> metrics =
      metric_names.empty() ? default_metric_columns(data.front()) : metric_names;
  const std::vector<std::string> names = legend_names(runs);
  std::vector<LinePanel> panels;
  for (const auto& metric : metrics) {
    LinePanel panel{metric, {}};
    for (size_t r = 0; r < data.size(); ++r) {
      if (data[r].has(metric))
        panel.series.push_back({names[r], data[r].at(x), data[r].at(metric)});
    }
    if (panel.series.empty()) {
      std::string columns;
      for (const auto& c : data.front().names) columns += (columns.empty() ? "" : ", ") + c;
      throw Error("plot: no run has the metric '" + metric + "' (" + runs.front() +
                  " has: " + columns + ")");
    }
    panels.push_back(std::move(panel));
  }
  return {line_plot_svg(title.empty() ? "Learning curves" : title, x, panels), panels.size()};
}

std::string transitions_of_runs_svg(const std::vector<std::string>& runs,
                                    const std::string& title) {
  if (runs.empty()) throw Error("plot: name at least one run directory");
  const std::vector<std::string> names = legend_names(runs);
  std::vector<HeatmapPanel> panels;
  for (size_t r = 0; r < runs.size(); ++r) panels.push_back(read_transitions(runs[r], names[r]));
  return heatmaps_svg(title.empty() ? "Mode-transition probabilities" : title, panels);
}

}  // namespace ogmp::report
