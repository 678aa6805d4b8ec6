#pragma once
// Outcomes sorted by where the object started relative to the robot's heading: on move-box the
// box starts at any bearing, and a box behind the robot means turning on the spot before
// walking to it. Where a task's falls come from shows here (e.g. most of them from the boxes
// that start behind), which the overall rates hide.
#include <nlohmann/json.hpp>
#include <vector>

#include "rl/evaluation.hpp"

namespace ogmp::app {

// Per episode, the angle in degrees, in [0, 180], between the robot's heading and the direction
// from the robot to the object at the end of the first step (0: straight ahead, 180: behind),
// from the trace names robot_x, robot_y, object_x, object_y and base_qw..base_qz. Empty when the
// trace lacks any of them (a task without an object) or an episode has no start trace.
std::vector<double> object_start_bearings(const rl::EvalResult& r);

struct BearingBin {
  double from = 0, to = 0;  // degrees, [from, to); the last bin includes 180
  int episodes = 0;
  double success = 0;  // share of the bin's episodes (0 where the task has no success metric)
  double fall = 0;     // share of the bin's episodes that ended in a fall (metric "fall")
};
// Bins of `width` degrees over [0, 180] of `bearings` (object_start_bearings(r), one per
// episode of r); empty when `bearings` is.
std::vector<BearingBin> bearing_bins(const rl::EvalResult& r, const std::vector<double>& bearings,
                                     double width = 30.0);

// The table, when the episodes' bearings fill at least two bins (soccer's ball always starts
// ahead, so it prints nothing there).
void print_bearing_table(const std::vector<BearingBin>& bins);
// [{from_deg, to_deg, episodes, success_rate, fall_rate}, ...].
nlohmann::json bearing_bins_json(const std::vector<BearingBin>& bins);

}  // namespace ogmp::app
