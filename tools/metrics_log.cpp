#include "tools/metrics_log.hpp"

#include "common/error.hpp"

namespace ogmp::tools {

MetricsLog::MetricsLog(const std::filesystem::path& file, const rl::EnvSpec& spec, bool append) {
  const bool header = !append || !std::filesystem::exists(file);
  out_.open(file, append ? std::ios::app : std::ios::trunc);
  if (!out_) throw Error("cannot write '" + file.string() + "'");
  out_.precision(9);
  if (!header) return;
  out_ << "iteration,env_steps,steps_per_s,mean_return,mean_length,episodes";
  for (const auto& m : spec.episode_metrics) out_ << ",episode/" << m;
  for (const auto& t : spec.reward_terms) out_ << ",reward/" << t;
  out_ << ",learning_rate,kl,surrogate_loss,value_loss,entropy,clip_fraction,grad_norm"
       << ",seconds_env,seconds_physics,seconds_task,seconds_inference,seconds_learner,seconds_total\n";
  out_.flush();
}

void MetricsLog::append(const rl::IterationLog& l) {
  out_ << l.iteration << ',' << l.env_steps << ',' << l.steps_per_s << ',' << l.mean_return << ',' << l.mean_length
       << ',' << l.episodes_finished;
  for (double v : l.episode_metrics) out_ << ',' << v;
  for (double v : l.reward_terms) out_ << ',' << v;
  const auto& u = l.update;
  out_ << ',' << u.learning_rate << ',' << u.mean.kl << ',' << u.mean.surrogate << ',' << u.mean.value << ','
       << u.mean.entropy << ',' << u.mean.clip_fraction << ',' << u.grad_norm << ',' << l.seconds_env << ','
       << l.seconds_physics << ',' << l.seconds_task << ',' << l.seconds_inference << ',' << l.seconds_learner << ',' << l.seconds_total << '\n';
  out_.flush();
}

}  // namespace ogmp::tools
