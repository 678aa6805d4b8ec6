#include "app/metrics_log.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"

namespace ogmp::app {

namespace {

std::string header_line(const rl::EnvSpec& spec) {
  std::string h = "iteration,env_steps,steps_per_s,mean_return,mean_length,episodes";
  for (const auto& m : spec.episode_metrics) h += ",episode/" + m;
  for (const auto& t : spec.reward_terms) h += ",reward/" + t;
  h += ",learning_rate,kl,surrogate_loss,value_loss,entropy,clip_fraction,grad_norm";
  h += ",seconds_env,seconds_physics,seconds_task,seconds_inference,seconds_learner,seconds_total";
  return h;
}

}  // namespace

MetricsLog::MetricsLog(const std::filesystem::path& file, const rl::EnvSpec& spec, int resumed_at) {
  const std::string header = header_line(spec);
  const bool appending = resumed_at >= 0 && std::filesystem::exists(file);
  if (appending) keep_rows_up_to(file, header, resumed_at);
  out_.open(file, appending ? std::ios::app : std::ios::trunc);
  if (!out_) throw Error("cannot write '" + file.string() + "'");
  out_.precision(9);
  file_ = file;
  if (!appending) {
    out_ << header << '\n';
    out_.flush();
    check_written();
  }
}

// A run stopped between checkpoints logged rows past the checkpoint it resumes from; it trains
// those iterations again, so their rows go (counted in dropped_).
void MetricsLog::keep_rows_up_to(const std::filesystem::path& file, const std::string& header,
                                 int iteration_limit) {
  std::istringstream in(read_file(file));
  std::string line, kept;
  std::getline(in, line);
  if (line != header) {
    throw Error("'" + file.string() +
                "': its header is not the one this run writes (another task or an older " +
                "build?); move the file aside to resume");
  }
  kept = header + "\n";
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    char* end = nullptr;
    const long iteration = std::strtol(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != ',') {
      throw Error("'" + file.string() + "':" + std::to_string(line_no) +
                  ": no iteration number at the start");
    }
    if (iteration <= iteration_limit)
      kept += line + "\n";
    else
      ++dropped_;
  }
  if (dropped_ > 0) write_file_atomic(file, kept);
}

void MetricsLog::append(const rl::IterationLog& l) {
  out_ << l.iteration << ',' << l.env_steps << ',' << l.steps_per_s << ',' << l.mean_return << ','
       << l.mean_length << ',' << l.episodes_finished;
  for (double v : l.episode_metrics) out_ << ',' << v;
  for (double v : l.reward_terms) out_ << ',' << v;
  const auto& u = l.update;
  out_ << ',' << u.learning_rate << ',' << u.mean.kl << ',' << u.mean.surrogate << ','
       << u.mean.value << ',' << u.mean.entropy << ',' << u.mean.clip_fraction << ',' << u.grad_norm
       << ',' << l.seconds_env << ',' << l.seconds_physics << ',' << l.seconds_task << ','
       << l.seconds_inference << ',' << l.seconds_learner << ',' << l.seconds_total << '\n';
  out_.flush();
  check_written();
}

// A stream that failed (a full disk, a removed directory) must stop the run with the reason,
// not leave a silently truncated metrics.csv.
void MetricsLog::check_written() {
  if (out_) return;
  const int err = errno;
  throw Error("cannot write '" + file_.string() +
              "': " + (err != 0 ? std::strerror(err) : "write failed"));
}

}  // namespace ogmp::app
