#include "app/eval_plots.hpp"

#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "report/svg_plot.hpp"

namespace fs = std::filesystem;

namespace ogmp::app {

using report::Circle;
using report::LinePanel;
using report::Path;
using report::Series;
using report::TrajectoryPanel;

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

void write_eval_plots(const fs::path& dir, const Config& config, const rl::EnvSpec& spec,
                      const rl::EvalResult& result, const EvalTraces& traces) {
  fs::create_directories(dir);
  if (!result.modes.empty()) {
    write_file_atomic(dir / "transition_matrix.svg",
                      report::heatmap_svg("Mode-transition probabilities (" +
                                              std::to_string(result.episodes.size()) + " episodes)",
                                          result.modes, result.transition_probabilities()));
  }
  const int rx = row_of(spec, "robot_x"), ry = row_of(spec, "robot_y");
  if (rx < 0 || ry < 0) return;
  const int ox = row_of(spec, "obstacle_x"), oy = row_of(spec, "obstacle_y");
  const int gx = row_of(spec, "goal_x"), gy = row_of(spec, "goal_y");
  const int bx = row_of(spec, "object_x"), by = row_of(spec, "object_y");
  const int tx = row_of(spec, "target_x"), ty = row_of(spec, "target_y");
  const int bz = row_of(spec, "base_z");
  auto radius = [&](const char* key, double fallback) {
    return config.has(key) ? config.real(key) : fallback;
  };
  // The first eight episodes, then up to four failures: what went wrong is worth a look.
  const int success_row = result.success_metric();
  auto failed = [&](size_t e) {
    return success_row >= 0 && result.episodes[e].metrics[static_cast<size_t>(success_row)] < 0.5;
  };
  std::vector<size_t> chosen;
  for (size_t e = 0; e < traces.traces().size() && chosen.size() < 8; ++e) chosen.push_back(e);
  for (size_t e = chosen.size(), failures = 0; e < traces.traces().size() && failures < 4; ++e) {
    if (failed(e)) {
      chosen.push_back(e);
      ++failures;
    }
  }
  std::vector<TrajectoryPanel> panels;
  LinePanel heights{"base height (m)", {}};
  const double dt = spec.control_dt > 0 ? spec.control_dt : 1.0;
  for (size_t e : chosen) {
    const auto& steps = traces.traces()[e];
    if (steps.empty()) continue;
    TrajectoryPanel p;
    std::ostringstream title;
    title << "episode " << e;
    if (success_row >= 0) title << (failed(e) ? " (failed)" : " (success)");
    p.title = title.str();
    Path robot, object;
    object.colour = "#ff7f0e";
    Series height{title.str(), {}, {}};
    for (size_t k = 0; k < steps.size(); ++k) {
      const auto& s = steps[k];
      robot.x.push_back(s[rx]);
      robot.y.push_back(s[ry]);
      if (bx >= 0 && by >= 0) {
        object.x.push_back(s[bx]);
        object.y.push_back(s[by]);
      }
      if (bz >= 0) {
        height.x.push_back(static_cast<double>(k + 1) * dt);
        height.y.push_back(s[bz]);
      }
    }
    p.paths.push_back(std::move(robot));
    if (!object.x.empty()) p.paths.push_back(std::move(object));
    if (bz >= 0) heights.series.push_back(std::move(height));
    const Eigen::VectorXf& last = steps.back();
    if (ox >= 0 && oy >= 0) {
      p.circles.push_back(
          {last[ox], last[oy], radius("env.collision_radius", 0.1), "#d62728", true});
      p.circles.push_back(
          {last[ox], last[oy], radius("oracle.avoid_distance", 0.5), "#d62728", false});
    }
    if (gx >= 0 && gy >= 0)
      p.circles.push_back({last[gx], last[gy], radius("env.goal_radius", 0.2), "#2ca02c", true});
    if (bx >= 0 && by >= 0)
      p.circles.push_back({last[bx], last[by], 0.1, "#ff7f0e", true});  // where the object ended
    if (tx >= 0 && ty >= 0)
      p.circles.push_back(
          {last[tx], last[ty], radius("oracle.detach_threshold", 0.4), "#2ca02c", false});
    panels.push_back(std::move(p));
  }
  if (!heights.series.empty()) {
    write_file_atomic(
        dir / "base_height.svg",
        report::line_plot_svg("Base height over the evaluated episodes", "time (s)", {heights}));
  }
  const std::string legend =
      ox >= 0 ? "Evaluated episodes (blue: robot; red: obstacle and avoid radius; green: goal)"
              : "Evaluated episodes (blue: robot, orange: object path and end, green: target's "
                "detach region)";
  write_file_atomic(dir / "trajectories.svg", report::trajectory_panels_svg(legend, panels));
}

}  // namespace ogmp::app
