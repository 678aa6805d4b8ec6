#pragma once
// Where each evaluated episode ended: the robot's and the object's distance to the target and
// the base's height at the last step. The success rate says how many episodes failed; these say
// how (soccer-stop: the robot stands at the target but the ball rolled on past it; move-box: the
// box stopped short). Grouped by why the episodes ended, with the time-limit episodes split by
// success, since those are the ones that ran their course and still failed.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rl/evaluation.hpp"

namespace ogmp::app {

struct EpisodeEndState {
  double robot_to_target = 0;   // m, horizontal
  double object_to_target = 0;  // m, horizontal
  double base_z = 0;            // m
};

// One per episode of r, from the trace names robot_x, robot_y, base_z, object_x, object_y,
// target_x and target_y of each episode's end trace. Empty when the trace lacks any of them (a
// task without an object or a target) or an episode has no end trace.
std::vector<EpisodeEndState> episode_end_states(const rl::EvalResult& r);

struct EndStateGroup {
  std::string label;  // the end cause; "time limit, succeeded" / "..., not succeeded" split
  int episodes = 0;
  EpisodeEndState median;  // each field's median over the group's episodes
};
// The groups, in the order of r.end_causes, that hold at least one episode; empty when `states`
// is (or r has no end causes).
std::vector<EndStateGroup> end_state_groups(const rl::EvalResult& r,
                                            const std::vector<EpisodeEndState>& states);

void print_end_state_table(const std::vector<EndStateGroup>& groups);
// {label: {episodes, median_robot_to_target_m, median_object_to_target_m, median_base_z_m}}.
nlohmann::json end_state_groups_json(const std::vector<EndStateGroup>& groups);

}  // namespace ogmp::app
