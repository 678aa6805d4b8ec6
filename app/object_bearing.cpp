#include "app/object_bearing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace ogmp::app {
namespace {

int metric_index(const rl::EvalResult& r, const std::string& name) {
  const auto it = std::find(r.metric_names.begin(), r.metric_names.end(), name);
  return it == r.metric_names.end() ? -1 : static_cast<int>(it - r.metric_names.begin());
}

double metric_of(const rl::EpisodeRecord& rec, int k) {
  return k >= 0 && static_cast<size_t>(k) < rec.metrics.size() ? rec.metrics[k] : 0.0;
}

}  // namespace

std::vector<double> object_start_bearings(const rl::EvalResult& r) {
  const auto traces = r.trace_values(
      {"robot_x", "robot_y", "object_x", "object_y", "base_qw", "base_qx", "base_qy", "base_qz"},
      &rl::EpisodeRecord::start_trace);
  std::vector<double> out;
  out.reserve(traces.size());
  for (const std::vector<double>& v : traces) {
    const double w = v[4], x = v[5], y = v[6], z = v[7];
    // The heading is the yaw of the base (z-y-x Euler angles of the quaternion).
    const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
    const double direction = std::atan2(v[3] - v[1], v[2] - v[0]);
    // The difference wrapped to (-pi, pi]; its magnitude is the bearing either side.
    const double diff = std::remainder(direction - yaw, 2.0 * M_PI);
    out.push_back(std::fabs(diff) * 180.0 / M_PI);
  }
  return out;
}

std::vector<BearingBin> bearing_bins(const rl::EvalResult& r, const std::vector<double>& bearings,
                                     double width) {
  if (bearings.empty() || bearings.size() != r.episodes.size() || !(width > 0)) return {};
  const int count = static_cast<int>(std::ceil(180.0 / width - 1e-9));
  std::vector<BearingBin> bins(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    bins[k].from = k * width;
    bins[k].to = std::min(180.0, (k + 1) * width);
  }
  const int success = r.success_metric(), fall = metric_index(r, "fall");
  for (size_t e = 0; e < bearings.size(); ++e) {
    const int k = std::min(count - 1, static_cast<int>(bearings[e] / width));
    BearingBin& bin = bins[static_cast<size_t>(k)];
    bin.episodes += 1;
    if (success >= 0) bin.success += metric_of(r.episodes[e], success) > 0.5 ? 1 : 0;
    if (fall >= 0) bin.fall += metric_of(r.episodes[e], fall) > 0.5 ? 1 : 0;
  }
  for (BearingBin& bin : bins) {
    if (bin.episodes == 0) continue;
    bin.success /= bin.episodes;
    bin.fall /= bin.episodes;
  }
  return bins;
}

void print_bearing_table(const std::vector<BearingBin>& bins) {
  const auto filled =
      std::count_if(bins.begin(), bins.end(), [](const BearingBin& b) { return b.episodes > 0; });
  if (filled < 2) return;
  std::printf("\n  %-28s %10s %10s %10s\n", "object's bearing at the start", "episodes", "success",
              "fall");
  for (const BearingBin& b : bins) {
    char range[40];
    std::snprintf(range, sizeof range, "%3.0f-%3.0f deg", b.from, b.to);
    std::printf("  %-28s %10d %9.1f%% %9.1f%%\n", range, b.episodes, 100.0 * b.success,
                100.0 * b.fall);
  }
}

nlohmann::json bearing_bins_json(const std::vector<BearingBin>& bins) {
  nlohmann::json out = nlohmann::json::array();
  for (const BearingBin& b : bins) {
    out.push_back({{"from_deg", b.from},
                   {"to_deg", b.to},
                   {"episodes", b.episodes},
                   {"success_rate", b.success},
                   {"fall_rate", b.fall}});
  }
  return out;
}

}  // namespace ogmp::app
