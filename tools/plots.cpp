#include "tools/plots.hpp"

#include <map>
#include <sstream>

#include "common/files.hpp"
#include "tools/svg_plot.hpp"

namespace fs = std::filesystem;

namespace ogmp::tools {
namespace {

int row_of(const rl::EnvSpec& spec, const std::string& name) {
  for (size_t i = 0; i < spec.trace_names.size(); ++i) {
    if (spec.trace_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

void EvalTraces::observe(const rl::StepBatch& b, const rl::Mask& counted) {
  const int n = std::min<int>(max_, static_cast<int>(b.trace.cols()));
  traces_.resize(static_cast<size_t>(n));
  for (int e = 0; e < n; ++e) {
    if (counted[e]) traces_[static_cast<size_t>(e)].push_back(b.trace.col(e));
  }
}

void write_learning_curves(const fs::path& run_dir) {
  std::istringstream in(read_file(run_dir / "metrics.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  std::map<std::string, std::vector<double>> data;
  while (std::getline(in, line)) {
    std::stringstream rs(line);
    size_t i = 0;
    for (std::string v; std::getline(rs, v, ',') && i < cols.size(); ++i) data[cols[i]].push_back(std::stod(v));
  }
  const auto& it = data["iteration"];
  std::vector<LinePanel> panels;
  panels.push_back({"mean return", {{"", it, data["mean_return"]}}});
  LinePanel episodes{"rate", {}};
  for (const auto& c : cols) {
    if (c.rfind("episode/", 0) == 0) episodes.series.push_back({c.substr(8), it, data[c]});
  }
  if (!episodes.series.empty()) panels.push_back(episodes);
  panels.push_back({"episode length (steps)", {{"", it, data["mean_length"]}}});
  LinePanel terms{"reward per step", {}};
  for (const auto& c : cols) {
    if (c.rfind("reward/", 0) == 0) terms.series.push_back({c.substr(7), it, data[c]});
  }
  panels.push_back(terms);
  write_file_atomic(run_dir / "learning_curves.svg", line_plot_svg("Training: " + run_dir.filename().string(), "iteration", panels));
}

void write_eval_plots(const fs::path& dir, const Config& config, const rl::EnvSpec& spec, const rl::EvalResult& result,
                      const EvalTraces& traces) {
  fs::create_directories(dir);
  if (!result.modes.empty()) {
    write_file_atomic(dir / "transition_matrix.svg",
                      heatmap_svg("Mode-transition probabilities (" + std::to_string(result.episodes.size()) + " episodes)",
                                  result.modes, result.transition_probabilities()));
  }
  const int rx = row_of(spec, "robot_x"), ry = row_of(spec, "robot_y");
  if (rx < 0 || ry < 0) return;
  const int ox = row_of(spec, "obstacle_x"), oy = row_of(spec, "obstacle_y");
  const int gx = row_of(spec, "goal_x"), gy = row_of(spec, "goal_y");
  auto radius = [&](const char* key, double fallback) { return config.has(key) ? config.real(key) : fallback; };
  // The first eight episodes, then up to four failures: what went wrong is worth a look.
  int success_row = -1;
  for (size_t k = 0; k < result.metric_names.size(); ++k) {
    if (result.metric_names[k] == "success") success_row = static_cast<int>(k);
  }
  auto failed = [&](size_t e) { return success_row >= 0 && result.episodes[e].metrics[static_cast<size_t>(success_row)] < 0.5; };
  std::vector<size_t> chosen;
  for (size_t e = 0; e < traces.traces().size() && chosen.size() < 8; ++e) chosen.push_back(e);
  for (size_t e = chosen.size(), failures = 0; e < traces.traces().size() && failures < 4; ++e) {
    if (failed(e)) {
      chosen.push_back(e);
      ++failures;
    }
  }
  std::vector<TrajectoryPanel> panels;
  for (size_t e : chosen) {
    const auto& steps = traces.traces()[e];
    if (steps.empty()) continue;
    TrajectoryPanel p;
    std::ostringstream title;
    title << "episode " << e;
    if (success_row >= 0) title << (failed(e) ? " (failed)" : " (success)");
    p.title = title.str();
    for (const auto& s : steps) {
      p.x.push_back(s[rx]);
      p.y.push_back(s[ry]);
    }
    const Eigen::VectorXf& last = steps.back();
    if (ox >= 0 && oy >= 0) {
      p.circles.push_back({last[ox], last[oy], radius("env.collision_radius", 0.1), "#d62728", true});
      p.circles.push_back({last[ox], last[oy], radius("oracle.avoid_distance", 0.5), "#d62728", false});
    }
    if (gx >= 0 && gy >= 0) p.circles.push_back({last[gx], last[gy], radius("env.goal_radius", 0.2), "#2ca02c", true});
    panels.push_back(std::move(p));
  }
  write_file_atomic(dir / "trajectories.svg",
                    trajectory_panels_svg("Evaluated episodes (red: obstacle and avoid radius, green: goal)", panels));
}

}  // namespace ogmp::tools
