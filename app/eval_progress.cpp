#include "app/eval_progress.hpp"

namespace ogmp::app {

EvalProgress::EvalProgress(int episodes, int max_episode_steps, std::FILE* out)
    : episodes_(episodes),
      max_steps_(max_episode_steps),
      out_(out),
      on_(max_episode_steps >= 4 && (long long)episodes * max_episode_steps >= kMinEnvSteps) {}

void EvalProgress::observe(const rl::Mask& running) {
  ++step_;
  if (!on_ || quarter_ > 3 || step_ < quarter_ * max_steps_ / 4) return;
  ++quarter_;
  std::fprintf(out_, "eval: step %d of %d, %d of %d episodes still running\n", step_, max_steps_,
               int(running.cast<int>().sum()), episodes_);
  std::fflush(out_);
}

}  // namespace ogmp::app
