#include "app/metrics_log.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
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
  file_ = file;
  if (appending) {
    keep_rows_up_to(file, header, resumed_at);
  } else {
    text_ = header + "\n";
  }
  out_.open(file, appending ? std::ios::app : std::ios::trunc);
  if (!out_) throw Error("cannot write '" + file.string() + "'");
  out_.precision(9);
  if (!appending) {
    out_ << text_;
    out_.flush();
    check_written();
  }
  remember_file();
}

// A run stopped between checkpoints logged rows past the checkpoint it resumes from; it trains
// those iterations again, so their rows go (counted in dropped_).
void MetricsLog::keep_rows_up_to(const std::filesystem::path& file, const std::string& header,
                                 int iteration_limit) {
  const std::string whole = read_file(file);
  std::istringstream in(whole);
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
  // Also rewritten when only blank lines or a last newline differ: the file must hold text_.
  if (kept != whole) write_file_atomic(file, kept);
  text_ = std::move(kept);
}

void MetricsLog::append(const rl::IterationLog& l) {
  std::ostringstream row;
  row.precision(9);
  row << l.iteration << ',' << l.env_steps << ',' << l.steps_per_s << ',' << l.mean_return << ','
      << l.mean_length << ',' << l.episodes_finished;
  for (double v : l.episode_metrics) row << ',' << v;
  for (double v : l.reward_terms) row << ',' << v;
  const auto& u = l.update;
  row << ',' << u.learning_rate << ',' << u.mean.kl << ',' << u.mean.surrogate << ','
      << u.mean.value << ',' << u.mean.entropy << ',' << u.mean.clip_fraction << ',' << u.grad_norm
      << ',' << l.seconds_env << ',' << l.seconds_physics << ',' << l.seconds_task << ','
      << l.seconds_inference << ',' << l.seconds_learner << ',' << l.seconds_total << '\n';
  if (!file_is_ours()) restore();
  out_ << row.str();
  out_.flush();
  check_written();
  text_ += row.str();
}

// The same file (device and inode) at the size this log left it.
bool MetricsLog::file_is_ours() const {
  struct stat st {};
  if (::stat(file_.c_str(), &st) != 0) return false;
  return static_cast<unsigned long long>(st.st_ino) == inode_ &&
         static_cast<unsigned long long>(st.st_dev) == device_ &&
         static_cast<unsigned long long>(st.st_size) == text_.size();
}

void MetricsLog::restore() {
  std::fprintf(stderr,
               "warning: '%s' was replaced, removed or changed by another program while this run "
               "was writing it; writing the run's %zu bytes back\n",
               file_.c_str(), text_.size());
  out_.close();
  write_file_atomic(file_, text_);
  out_.clear();
  out_.open(file_, std::ios::app);
  if (!out_) throw Error("cannot write '" + file_.string() + "'");
  remember_file();
  ++restored_;
}

void MetricsLog::remember_file() {
  struct stat st {};
  if (::stat(file_.c_str(), &st) != 0) {
    throw Error("cannot read back '" + file_.string() + "': " + std::strerror(errno));
  }
  inode_ = static_cast<unsigned long long>(st.st_ino);
  device_ = static_cast<unsigned long long>(st.st_dev);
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
