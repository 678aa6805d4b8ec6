// metrics.csv: a header naming every metric and reward term, one row per iteration, and on a
// resume the rows past the checkpoint dropped (they are trained again).
#include "app/metrics_log.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kHeader =
    "iteration,env_steps,steps_per_s,mean_return,mean_length,episodes,episode/success,reward/"
    "goal,reward/effort,"
    "learning_rate,kl,surrogate_loss,value_loss,entropy,clip_fraction,grad_norm,"
    "seconds_env,seconds_physics,seconds_task,seconds_inference,seconds_learner,seconds_total";

rl::EnvSpec spec() {
  rl::EnvSpec s;
  s.episode_metrics = {"success"};
  s.reward_terms = {"goal", "effort"};
  return s;
}

rl::IterationLog log_of(int iteration) {
  rl::IterationLog l;
  l.iteration = iteration;
  l.env_steps = 100LL * iteration;
  l.steps_per_s = 2000;
  l.mean_return = 0.5 * iteration;
  l.mean_length = 10;
  l.episodes_finished = 3;
  l.episode_metrics = {0.25};
  l.reward_terms = {1.5, -0.125};
  l.update.learning_rate = 0.001f;
  l.update.mean.kl = 0.01;
  l.update.grad_norm = 2;
  l.seconds_total = 1;
  return l;
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string read_file_or_empty(const fs::path& file) {
  return fs::exists(file) ? read_file(file) : std::string();
}

}  // namespace

TEST_CASE("a new metrics log writes the header, then one row per iteration", "[app][metrics_log]") {
  const fs::path file = test::scratch("new_metrics.csv");
  {
    app::MetricsLog log(file, spec(), -1);
    CHECK(log.dropped_rows() == 0);
    log.append(log_of(1));
  }
  const auto lines = lines_of(file);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == kHeader);
  CHECK(lines[1] == "1,100,2000,0.5,10,3,0.25,1.5,-0.125,0.00100000005,0.01,0,0,0,0,2,0,0,0,0,0,1");
}

TEST_CASE("a resumed metrics log keeps the rows up to the checkpoint and appends after them",
          "[app][metrics_log]") {
  const fs::path file = test::scratch("resumed_metrics.csv");
  {
    app::MetricsLog log(file, spec(), -1);
    for (int i = 1; i <= 4; ++i) log.append(log_of(i));
  }
  {
    app::MetricsLog log(file, spec(), 2);  // the checkpoint is iteration 2's
    CHECK(log.dropped_rows() == 2);
    log.append(log_of(3));
  }
  const auto lines = lines_of(file);
  REQUIRE(lines.size() == 4);
  CHECK(lines[1].rfind("1,", 0) == 0);
  CHECK(lines[2].rfind("2,", 0) == 0);
  CHECK(lines[3].rfind("3,", 0) == 0);

  SECTION("nothing past the checkpoint: nothing dropped") {
    app::MetricsLog log(file, spec(), 3);
    CHECK(log.dropped_rows() == 0);
  }
  SECTION("a resume without a metrics file starts a new one") {
    fs::remove(file);
    app::MetricsLog log(file, spec(), 3);
    CHECK(lines_of(file) == std::vector<std::string>{kHeader});
  }
}

TEST_CASE("a resumed metrics log refuses another header or a row without an iteration",
          "[app][metrics_log][bad_input]") {
  const fs::path file = test::scratch("bad_metrics.csv");
  write_file_atomic(file, "iteration,something_else\n1,2\n");
  CHECK_THROWS_WITH(app::MetricsLog(file, spec(), 1),
                    Contains("its header is not the one this run writes"));
  write_file_atomic(file, kHeader + "\n1,100\nx,200\n");
  CHECK_THROWS_WITH(app::MetricsLog(file, spec(), 1),
                    Contains(file.string() + "':3: no iteration number"));
}

TEST_CASE("a metrics log whose file another program replaced, removed or cut writes its rows back",
          "[app][metrics_log]") {
  const fs::path file = test::scratch("replaced_metrics.csv");
  app::MetricsLog log(file, spec(), -1);
  log.append(log_of(1));
  log.append(log_of(2));
  const std::string two_rows = read_file(file);
  SECTION("replaced by an older version (a git stash or checkout renames a new file in)") {
    write_file_atomic(file, kHeader + "\n");
  }
  SECTION("removed") {
    fs::remove(file);
  }
  SECTION("cut short in place") {
    fs::resize_file(file, kHeader.size() + 1);
  }
  SECTION("left alone") {}
  const bool touched = read_file_or_empty(file) != two_rows;
  log.append(log_of(3));
  log.append(log_of(4));  // the writes after the restore go to the restored file
  const auto lines = lines_of(file);
  REQUIRE(lines.size() == 5);
  for (int i = 1; i <= 4; ++i) CHECK(lines[i].rfind(std::to_string(i) + ",", 0) == 0);
  CHECK(log.restored_count() == (touched ? 1 : 0));
}
