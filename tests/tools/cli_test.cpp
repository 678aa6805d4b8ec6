// The `ogmp` command as a user runs it: bad input gives a clear message and a non-zero exit;
// a short train + eval writes the run directory it promises.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/files.hpp"
#include "run_ogmp.hpp"
#include "tests/support/committed_runs.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::test::check_fails_with;
using ogmp::test::Result;
using ogmp::test::run_ogmp;
using ogmp::test::scratch;

namespace {

// metrics.csv without the timing columns (those legitimately differ run to run).
std::string metrics_without_timing(const fs::path& file) {
  std::istringstream in(ogmp::read_file(file));
  std::string line, out;
  std::getline(in, line);
  std::vector<bool> keep;
  std::stringstream header(line);
  for (std::string col; std::getline(header, col, ',');) {
    keep.push_back(col.find("seconds") == std::string::npos && col != "steps_per_s");
  }
  while (std::getline(in, line)) {
    std::stringstream row(line);
    size_t i = 0;
    for (std::string v; std::getline(row, v, ','); ++i) {
      if (keep[i]) out += v + ",";
    }
    out += "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("ogmp --help lists the verbs", "[cli]") {
  const Result r = run_ogmp("--help");
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Contains("train") && Contains("eval") && Contains("bench"));
  CHECK(run_ogmp("train --help").status == 0);
  CHECK(run_ogmp("eval --help").status == 0);
}

TEST_CASE("an unknown verb is named, with the verbs there are", "[cli][bad_input]") {
  check_fails_with("foo",
                   {"'foo' is not a verb of `ogmp`", "train", "eval", "bench", "ogmp --help"});
  check_fails_with("foo --help", {"'foo' is not a verb of `ogmp`"});
  check_fails_with("bench foo", {"'foo' is not a verb of `ogmp bench`", "ppo"});
  // No verb at all: CLI11's own message.
  check_fails_with("", {"A subcommand is required"});
}

TEST_CASE("bad input is named and exits non-zero", "[cli][bad_input]") {
  check_fails_with("train --task soccer-dribble", {"unknown task 'soccer-dribble'", "reach-avoid"});

  const fs::path bad = scratch("bad.toml");
  { std::ofstream(bad) << "[env]\nnum_envs = = 3\n"; }
  check_fails_with("train --config " + bad.string(), {bad.string() + ":2", "malformed TOML"});

  const fs::path unknown = scratch("unknown.toml");
  { std::ofstream(unknown) << "[ppo]\nlearning_rte = 0.1\n"; }
  check_fails_with("train --config " + unknown.string(),
                   {"unknown config key 'ppo.learning_rte'", unknown.string()});

  check_fails_with("train --set ppo.bogus=1", {"unknown config key 'ppo.bogus'"});

  check_fails_with("train --envs -4", {"env.num_envs", "--envs -4", "at least 1"});

  check_fails_with("train --iterations 0", {"train.iterations", "at least 1"});

  check_fails_with("train --set ppo.gamma=1.5", {"ppo.gamma", "at most 1"});

  check_fails_with("train --config /nonexistent/ogmp.toml",
                   {"cannot open config file '/nonexistent/ogmp.toml'"});

  check_fails_with("eval --run /nonexistent/run", {"not a run directory"});

  // Counts given on the command line are checked before anything runs: 0 episodes is not
  // "the default", and a negative thread count is not "all cores".
  const std::string run = ogmp::test::committed_run("reach-avoid");
  check_fails_with("eval --run " + run + " --episodes 0", {"--episodes", "0"});
  check_fails_with("eval --run " + run + " --episodes -5", {"--episodes", "-5"});
  check_fails_with("eval --run " + run + " --threads -1", {"--threads", "-1"});
  check_fails_with("play --checkpoint " + run + "/checkpoints/latest.ckpt --threads 0",
                   {"--threads", "0"});
  check_fails_with("bench task --threads -2", {"--threads", "-2"});
  check_fails_with("bench engine --robot hector_v1 --threads -2", {"--threads", "-2"});
  check_fails_with("bench ppo --threads -2", {"--threads", "-2"});
  check_fails_with("bench all --threads -2", {"--threads", "-2"});
  fs::remove(bad);
  fs::remove(unknown);
}

TEST_CASE("train then eval writes a complete run directory", "[cli][integration]") {
  const fs::path run = scratch("run");
  Result r = run_ogmp("train --iterations 3 --envs 64 --seed 3 --out " + run.string() +
                      " --set eval.episodes=50");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("[1/3]") && Contains("steps/s") && Contains("ETA") &&
                           Contains("success") && Contains("physics") && Contains("learn"));
  CHECK(fs::exists(run / "config.toml"));
  CHECK(fs::exists(run / "checkpoints" / "latest.ckpt"));
  CHECK(fs::exists(run / "checkpoints" / "iter_000003.ckpt"));
  const std::string csv = ogmp::read_file(run / "metrics.csv");
  CHECK_THAT(csv, Contains("reward/tracking_position") && Contains("reward/preference") &&
                      Contains("episode/success"));
  const auto j = nlohmann::json::parse(ogmp::read_file(run / "eval.json"));
  CHECK(j["episodes"] == 50);
  CHECK(j.contains("success_rate"));
  CHECK(j["modes"] == std::vector<std::string>{"reach", "avoid"});
  CHECK(j["transition_matrix"].size() == 2);

  const fs::path out = scratch("eval.json");
  r = run_ogmp("eval --run " + run.string() + " --episodes 20 --seed 5 --json " + out.string());
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("mode transitions"));
  const auto e = nlohmann::json::parse(ogmp::read_file(out));
  CHECK(e["episodes"] == 20);
  double total = 0;
  for (const auto& row : e["transition_matrix"])
    for (double v : row) total += v;
  CHECK(total == Approx(1.0));

  // play: one episode, recorded for replay.
  const fs::path rec = scratch("play.json");
  r = run_ogmp("play --checkpoint " + (run / "checkpoints" / "latest.ckpt").string() +
               " --record " + rec.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto p = nlohmann::json::parse(ogmp::read_file(rec));
  CHECK(p["task"] == "reach-avoid");
  CHECK(p["frames"].size() > 0);
  CHECK(p["state_names"][0] == "robot_x");
  CHECK(p["frames"][0]["state"].size() == p["state_names"].size());
  fs::remove(rec);

  // A damaged latest.ckpt is reported and passed over for the newest intact iter_N.ckpt; with
  // no intact checkpoint left, nothing is loaded.
  const std::string bytes = ogmp::read_file(run / "checkpoints" / "latest.ckpt");
  fs::remove(run / "checkpoints" / "latest.ckpt");  // a hard link to iter_000003.ckpt
  ogmp::write_file_atomic(run / "checkpoints" / "latest.ckpt", bytes.substr(0, bytes.size() / 2));
  r = run_ogmp("eval --run " + run.string() + " --episodes 5");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Contains("latest.ckpt") && Contains("truncated") &&
                           Contains("using iter_000003.ckpt"));
  for (const auto& f : fs::directory_iterator(run / "checkpoints"))
    ogmp::write_file_atomic(f.path(), "junk");
  check_fails_with("eval --run " + run.string(), {"no intact checkpoint"});

  // Refuses to overwrite a run.
  check_fails_with("train --iterations 1 --out " + run.string(), {"already holds a run"});
  fs::remove_all(run);
  fs::remove(out);
}

TEST_CASE("the same seed gives the same metrics on 1 and 2 threads, and after a resume",
          "[cli][integration][determinism]") {
  const fs::path a = scratch("t1"), b = scratch("t2"), c = scratch("resumed");
  const std::string common = " --iterations 4 --envs 100 --seed 11 --no-eval";
  REQUIRE(run_ogmp("train --threads 1 --out " + a.string() + common).status == 0);
  REQUIRE(run_ogmp("train --threads 2 --out " + b.string() + common).status == 0);
  CHECK(metrics_without_timing(a / "metrics.csv") == metrics_without_timing(b / "metrics.csv"));
  REQUIRE(run_ogmp("train --threads 2 --iterations 2 --envs 100 --seed 11 --no-eval --out " +
                   c.string())
              .status == 0);
  const Result r = run_ogmp("train --resume " + c.string() + " --iterations 4 --no-eval");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(metrics_without_timing(c / "metrics.csv") == metrics_without_timing(a / "metrics.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(c);
}

TEST_CASE("a resume after a stop between checkpoints drops the rows it trains again",
          "[cli][integration][determinism]") {
  const fs::path straight = scratch("stop_straight"), stopped = scratch("stop_stopped");
  const std::string common =
      " --envs 100 --seed 11 --threads 1 --no-eval --set train.checkpoint_every=2";
  REQUIRE(run_ogmp("train --iterations 4 --out " + straight.string() + common).status == 0);
  // Stopped after iteration 3: its metrics have three rows, its newest checkpoint is iteration 2's.
  REQUIRE(run_ogmp("train --iterations 3 --out " + stopped.string() + common).status == 0);
  fs::copy_file(stopped / "checkpoints" / "iter_000002.ckpt",
                stopped / "checkpoints" / "latest.ckpt", fs::copy_options::overwrite_existing);
  const Result r = run_ogmp("train --resume " + stopped.string() + " --iterations 4 --no-eval");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("dropped 1 rows past the checkpoint's iteration 2"));
  CHECK(metrics_without_timing(stopped / "metrics.csv") ==
        metrics_without_timing(straight / "metrics.csv"));

  // A metrics file this run did not write is refused, not appended to.
  std::ofstream(stopped / "metrics.csv") << "iteration,something_else\n1,2\n";
  check_fails_with("train --resume " + stopped.string() + " --iterations 5 --no-eval",
                   {"stop_stopped/metrics.csv", "header is not the one this run writes"});
  fs::remove_all(straight);
  fs::remove_all(stopped);
}

TEST_CASE(
    "train --init-from starts a new run from another run's checkpoint, with the changes it names",
    "[cli][integration]") {
  const fs::path source = scratch("init_source"), same = scratch("init_same"),
                 changed = scratch("init_changed"), resumed = scratch("init_resumed");
  const std::string common = " --threads 1 --no-eval";
  REQUIRE(run_ogmp("train --iterations 2 --envs 100 --seed 11 --out " + source.string() + common)
              .status == 0);
  fs::copy(source, resumed, fs::copy_options::recursive);

  // Without a change it is the source run resumed: the same rows, numbered on from the source.
  const Result r = run_ogmp("train --init-from " + source.string() + " --iterations 4 --out " +
                            same.string() + common);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("Starting from " + source.string() + " at iteration 2"));
  REQUIRE(run_ogmp("train --resume " + resumed.string() + " --iterations 4" + common).status == 0);
  const std::string resumed_rows = metrics_without_timing(resumed / "metrics.csv");
  const std::string resumed_tail = resumed_rows.substr(resumed_rows.find("\n3,") + 1);
  CHECK(metrics_without_timing(same / "metrics.csv") == resumed_tail);
  const std::string config = ogmp::read_file(same / "config.toml");
  CHECK_THAT(config, Contains("init_from = '" + source.string() + "'"));
  CHECK_THAT(config, Contains("num_envs = 100"));

  // With a change the new run trains under it; the source run is left as it was.
  const std::string source_metrics = ogmp::read_file(source / "metrics.csv");
  REQUIRE(run_ogmp("train --init-from " + source.string() +
                   " --set reward.preference_weight=0 --iterations 3 --out " + changed.string() +
                   common)
              .status == 0);
  CHECK_THAT(ogmp::read_file(changed / "config.toml"), Contains("preference_weight = 0"));
  CHECK(metrics_without_timing(changed / "metrics.csv") !=
        resumed_tail.substr(0, resumed_tail.find("\n4,") + 1));
  CHECK(ogmp::read_file(source / "metrics.csv") == source_metrics);
  // It resumes as any run does.
  REQUIRE(run_ogmp("train --resume " + changed.string() + " --iterations 4" + common).status == 0);

  check_fails_with("train --init-from " + source.string() + " --resume " + resumed.string(),
                   {"pass only one"});
  check_fails_with("train --init-from " + source.string() + " --set env.num_envs=50 --out " +
                       scratch("x").string(),
                   {"env.num_envs", "must stay", "100"});
  check_fails_with(
      "train --init-from " + source.string() + " --envs 50 --out " + scratch("x").string(),
      {"--init-from keeps"});
  // Even the default task named outright: the source decides the task.
  check_fails_with(
      "train --init-from " + source.string() + " --task reach-avoid --out " + scratch("x").string(),
      {"--init-from keeps"});
  check_fails_with("train --resume " + resumed.string() + " --task reach-avoid --iterations 5",
                   {"only --iterations"});
  const fs::path not_made = scratch("init_not_made");
  check_fails_with(
      "train --init-from " + source.string() + " --iterations 2 --out " + not_made.string(),
      {"at iteration 2 already", "pass --iterations above it"});
  CHECK_FALSE(fs::exists(not_made));
  const fs::path missing = scratch("missing");
  check_fails_with("train --init-from " + missing.string() + " --out " + scratch("x").string(),
                   {"'" + missing.string() + "' is not a run directory"});
  check_fails_with(
      "train --set train.init_from=" + source.string() + " --out " + scratch("x").string(),
      {"pass --init-from"});
  for (const fs::path& p : {source, same, changed, resumed}) fs::remove_all(p);
}

#ifdef OGMP_HAVE_ENGINE
// Paper Table I: every task-robot pair trains end to end, and eval prints the table and plots.
TEST_CASE("every Table I task-robot pair trains and evaluates", "[cli][integration][loco]") {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"soccer-stop", "hector_v1"},  {"soccer-kick", "berkeley_humanoid"},
      {"soccer-kick", "unitree_g1"}, {"soccer-kick", "unitree_h1"},
      {"move-box", "hector_v1"},     {"move-box", "berkeley_humanoid"},
      {"move-box", "unitree_g1"},    {"move-box", "unitree_h1"}};
  for (const auto& [task, robot] : pairs) {
    const fs::path run = scratch(task + "-" + robot);
    Result r =
        run_ogmp("train --task " + task + " --robot " + robot + " --iterations 1 --envs 8 --out " +
                 run.string() + " --set train.steps_per_env=8 --set eval.episodes=3 --no-eval");
    INFO(task << " / " << robot << "\n" << r.output);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output, Contains("Training " + task + " with " + robot));
    const fs::path json = run / "eval.json";
    r = run_ogmp("eval --run " + run.string() + " --json " + json.string() + " --plots " +
                 (run / "plots").string());
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output, Contains("success") && Contains("fall") && Contains("avg contacts") &&
                             Contains("mode transitions"));
    const auto j = nlohmann::json::parse(ogmp::read_file(json));
    for (const char* key :
         {"success_rate", "fall_rate", "avg_contacts", "transition_matrix", "modes", "episodes"}) {
      CHECK(j.contains(key));
    }
    CHECK(j["episodes"] == 3);
    CHECK(j["modes"] == std::vector<std::string>{"reach", "manipulate", "detach"});
    CHECK(fs::exists(run / "plots" / "transition_matrix.svg"));
    CHECK(fs::exists(run / "plots" / "trajectories.svg"));
    CHECK(fs::exists(run / "plots" / "base_height.svg"));
    if (task == "soccer-kick" && robot == "berkeley_humanoid") {
      const fs::path rec = run / "play.json";
      r = run_ogmp("play --checkpoint " + (run / "checkpoints" / "latest.ckpt").string() +
                   " --record " + rec.string());
      REQUIRE(r.status == 0);
      const auto p = nlohmann::json::parse(ogmp::read_file(rec));
      CHECK(p["robot"] == "berkeley_humanoid");
      CHECK(p["state_names"].size() == 17 + 12);  // pose, object, target, mode and the 12 joints
    }
    fs::remove_all(run);
  }
}

TEST_CASE("an unknown robot for a task is named", "[cli][bad_input][loco]") {
  check_fails_with("train --task soccer-kick --robot atlas", {"no settings for robot 'atlas'"});
}
#endif
