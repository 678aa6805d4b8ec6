#pragma once
// Figures of several runs for `ogmp plot`: their learning curves on shared axes (one panel per
// metric, one line per run) from each metrics.csv, and their mode-transition matrices side by
// side on one colour scale from each eval.json. Errors start with "plot:".
#include <cstddef>
#include <string>
#include <vector>

#include "report/svg_plot.hpp"

namespace ogmp::report {

// A run's name in the legend: its directory name, or the whole path where two runs share it.
std::vector<std::string> legend_names(const std::vector<std::string>& runs);
// The transition matrix and mode names `ogmp eval` wrote (the run's eval.json, or `run` is the
// JSON file itself), checked for shape and values; `name` becomes the panel's title.
HeatmapPanel read_transitions(const std::string& run, const std::string& name);

struct RunsFigure {
  std::string svg;
  std::size_t panels = 0;
};
// x: the column of the x axis (env_steps, iteration); metrics empty: mean_return, mean_length
// and every episode/* column of the first run; title empty: "Learning curves".
RunsFigure learning_curves_of_runs(const std::vector<std::string>& runs, const std::string& x,
                                   const std::vector<std::string>& metrics,
                                   const std::string& title);
// title empty: "Mode-transition probabilities".
std::string transitions_of_runs_svg(const std::vector<std::string>& runs, const std::string& title);

}  // namespace ogmp::report
