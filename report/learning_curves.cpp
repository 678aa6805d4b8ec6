#include "report/learning_curves.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "report/metrics_csv.hpp"
#include "report/svg_plot.hpp"

namespace fs = std::filesystem;

namespace ogmp::report {

void write_learning_curves(const fs::path& run_dir) {
  const fs::path file = run_dir / "metrics.csv";
  const MetricColumns m = read_metrics_csv(file);
  const auto column = [&](const std::string& name) -> const std::vector<double>& {
    if (!m.has(name)) throw Error("'" + file.string() + "' has no column '" + name + "'");
    return m.at(name);
  };
  const auto& it = column("iteration");
  std::vector<LinePanel> panels;
  panels.push_back({"mean return", {{"", it, column("mean_return")}}});
  LinePanel episodes{"rate", {}};
  for (const auto& c : m.names) {
    if (c.rfind("episode/", 0) == 0) episodes.series.push_back({c.substr(8), it, m.at(c)});
  }
  if (!episodes.series.empty()) panels.push_back(episodes);
  panels.push_back({"episode length (steps)", {{"", it, column("mean_length")}}});
  LinePanel terms{"reward per step", {}};
  for (const auto& c : m.names) {
    if (c.rfind("reward/", 0) == 0) terms.series.push_back({c.substr(7), it, m.at(c)});
  }
  panels.push_back(terms);
  write_file_atomic(run_dir / "learning_curves.svg",
                    line_plot_svg("Training: " + run_dir.filename().string(), "iteration", panels));
}

}  // namespace ogmp::report
