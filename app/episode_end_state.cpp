#include "app/episode_end_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ogmp::app {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace

std::vector<EpisodeEndState> episode_end_states(const rl::EvalResult& r) {
  const auto traces = r.trace_values(
      {"robot_x", "robot_y", "base_z", "object_x", "object_y", "target_x", "target_y"},
      &rl::EpisodeRecord::end_trace);
  std::vector<EpisodeEndState> out;
  out.reserve(traces.size());
  for (const std::vector<double>& v : traces) {
    EpisodeEndState s;
    s.robot_to_target = std::hypot(v[0] - v[5], v[1] - v[6]);
    s.object_to_target = std::hypot(v[3] - v[5], v[4] - v[6]);
    s.base_z = v[2];
    out.push_back(s);
  }
  return out;
}

std::vector<EndStateGroup> end_state_groups(const rl::EvalResult& r,
                                            const std::vector<EpisodeEndState>& states) {
  if (states.empty() || states.size() != r.episodes.size() || r.end_causes.empty()) return {};
  const int success = r.success_metric();
  // Group g: 2k for cause k; a time-limit episode that succeeded goes to 2k + 1.
  const size_t count = 2 * r.end_causes.size();
  std::vector<std::vector<double>> robot(count), object(count), height(count);
  for (size_t e = 0; e < states.size(); ++e) {
    const rl::EpisodeRecord& rec = r.episodes[e];
    if (rec.end_cause < 0 || static_cast<size_t>(rec.end_cause) >= r.end_causes.size()) continue;
    const bool succeeded = success >= 0 && static_cast<size_t>(success) < rec.metrics.size() &&
                           rec.metrics[static_cast<size_t>(success)] > 0.5;
    const size_t g = 2 * static_cast<size_t>(rec.end_cause) + (succeeded ? 1 : 0);
    robot[g].push_back(states[e].robot_to_target);
    object[g].push_back(states[e].object_to_target);
    height[g].push_back(states[e].base_z);
  }
  std::vector<EndStateGroup> out;
  for (size_t k = 0; k < r.end_causes.size(); ++k) {
    const std::string& cause = r.end_causes[k];
    const bool split = success >= 0 && cause == "time limit";
    for (size_t g : {2 * k + 1, 2 * k}) {  // succeeded first
      if (robot[g].empty()) continue;
      EndStateGroup group;
      group.label = !split ? cause : cause + (g % 2 == 1 ? ", succeeded" : ", not succeeded");
      group.episodes = static_cast<int>(robot[g].size());
      group.median = {median(robot[g]), median(object[g]), median(height[g])};
      out.push_back(group);
    }
  }
  return out;
}

void print_end_state_table(const std::vector<EndStateGroup>& groups) {
  if (groups.empty()) return;
  std::printf("\n  %-30s %9s %14s %15s %8s\n", "where episodes ended (medians)", "episodes",
              "robot->target", "object->target", "base z");
  for (const EndStateGroup& g : groups) {
    std::printf("  %-30s %9d %12.2f m %13.2f m %6.2f m\n", g.label.c_str(), g.episodes,
                g.median.robot_to_target, g.median.object_to_target, g.median.base_z);
  }
}

nlohmann::json end_state_groups_json(const std::vector<EndStateGroup>& groups) {
  nlohmann::json j = nlohmann::json::object();
  for (const EndStateGroup& g : groups) {
    j[g.label] = {{"episodes", g.episodes},
                  {"median_robot_to_target_m", g.median.robot_to_target},
                  {"median_object_to_target_m", g.median.object_to_target},
                  {"median_base_z_m", g.median.base_z}};
  }
  return j;
}

}  // namespace ogmp::app
