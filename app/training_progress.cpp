#include "app/training_progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ogmp::app {
namespace {

// The task's success rate over the episode window; NaN for a task without one.
double success_or_nan(const rl::EnvSpec& spec, const rl::IterationLog& log) {
  const int k = spec.success_metric();
  return k < 0 ? std::nan("") : log.episode_metrics[static_cast<size_t>(k)];
}

}  // namespace

std::string format_duration(double s) {
  const long long t = std::llround(std::max(0.0, s));
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof(buf), "%lldh%02lldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(buf, sizeof(buf), "%lldm%02llds", t / 60, t % 60);
  return buf;
}

std::string progress_line(const rl::EnvSpec& spec, const Trainer::Progress& p) {
  const rl::IterationLog& log = p.log;
  const double eta =
      p.elapsed_s / (log.iteration - p.first_iteration) * (p.iterations - log.iteration);
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "[%*d/%d] %8.0f steps/s | return %8.3f | length %6.1f | success %5.1f%% | lr %.2e "
                "| kl %.4f | "
                "physics %.2fs task %.2fs infer %.2fs learn %.2fs | ETA %s",
                static_cast<int>(std::to_string(p.iterations).size()), log.iteration, p.iterations,
                log.steps_per_s, log.mean_return, log.mean_length,
                100.0 * success_or_nan(spec, log), log.update.learning_rate, log.update.mean.kl,
                log.seconds_physics, log.seconds_task, log.seconds_inference, log.seconds_learner,
                format_duration(eta).c_str());
  std::string line = buf;
  // Data-parallel runs: each rank's own rollout rate, so that a slow rank shows.
  if (!log.rank_steps_per_s.empty()) {
    line += " | ranks";
    for (double r : log.rank_steps_per_s) {
      std::snprintf(buf, sizeof(buf), " %.0f", r);
      line += buf;
    }
    line += " steps/s";
  }
  return line;
}

}  // namespace ogmp::app
