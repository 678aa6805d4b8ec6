#pragma once
// Small dependency-free SVG plots for run directories: learning curves, transition-matrix
// heatmaps and 2-D trajectory panels. SVG opens in any browser and diffs as text.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ogmp::report {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

// One panel per entry of `panels` (each with its own y label), sharing the x axis label.
struct LinePanel {
  std::string ylabel;
  std::vector<Series> series;
};
std::string line_plot_svg(const std::string& title, const std::string& xlabel,
                          const std::vector<LinePanel>& panels);

// Row = from, column = to; cells coloured by value and labelled with it.
std::string heatmap_svg(const std::string& title, const std::vector<std::string>& labels,
                        const Eigen::MatrixXd& m);

// Several heatmaps side by side on one colour scale (e.g. the transition matrices of a run with
// and without the preference term), each under its own title.
struct HeatmapPanel {
  std::string title;
  std::vector<std::string> labels;
  Eigen::MatrixXd m;
};
std::string heatmaps_svg(const std::string& title, const std::vector<HeatmapPanel>& panels);

struct Circle {
  double x, y, r;
  std::string colour;
  bool filled;
};
struct Path {
  std::vector<double> x, y;
  std::string colour = "#1f77b4";
};
struct TrajectoryPanel {
  std::string title;
  std::vector<Path> paths;      // robot, object, ...
  std::vector<Circle> circles;  // obstacles, goal regions
};
std::string trajectory_panels_svg(const std::string& title,
                                  const std::vector<TrajectoryPanel>& panels);

}  // namespace ogmp::report
