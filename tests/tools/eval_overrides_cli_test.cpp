// `ogmp eval --run DIR --set key=value`: one key of the run's own config changed for one
// evaluation, everything else as the run trained, the change said and kept in the JSON, the run
// itself untouched.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/tools/run_ogmp.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::test::check_fails_with;
using ogmp::test::read_json;
using ogmp::test::run_ogmp;

namespace {

const std::string kBhKick = ogmp::test::bh_soccer_kick_run();

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("eval --set on a run lays one key over the run's own config", "[cli][integration]") {
  const ogmp::test::TempDir tmp("eval_overrides");
  const fs::path config = fs::path(kBhKick) / "config.toml";
  const std::string config_before = file_text(config);

  // eval.seed through --set and through --seed: the same episodes, so every other key is the
  // run's own (had --set started from the task's defaults, the solver and gains would differ).
  const auto by_flag = run_ogmp("eval --run " + kBhKick + " --episodes 2 --threads 1 --seed 5 " +
                                "--json " + (tmp / "flag.json").string());
  INFO(by_flag.output);
  REQUIRE(by_flag.status == 0);
  CHECK_THAT(by_flag.output, !Contains("change"));
  const auto by_set = run_ogmp("eval --run " + kBhKick + " --episodes 2 --threads 1 --set " +
                               "eval.seed=5 --json " + (tmp / "set.json").string());
  INFO(by_set.output);
  REQUIRE(by_set.status == 0);
  CHECK_THAT(by_set.output, Contains("with 1 change to its config"));
  CHECK_THAT(by_set.output, Contains("eval.seed: 20261213 -> 5"));
  const nlohmann::json a = read_json(tmp / "flag.json");
  const nlohmann::json b = read_json(tmp / "set.json");
  CHECK(b["per_episode"] == a["per_episode"]);
  CHECK_FALSE(a.contains("config_changes"));
  REQUIRE(b["config_changes"].size() == 1);
  CHECK(b["config_changes"][0]["key"] == "eval.seed");
  CHECK(b["config_changes"][0]["run"] == "20261213");
  CHECK(b["config_changes"][0]["eval"] == "5");

  // A change that matters: base bounds of 1 cm end every episode on a bound within a few steps.
  const auto tight = run_ogmp(
      "eval --run " + kBhKick + " --episodes 2 --threads 1 --rho-terminations " +
      "--set 'termination.base_rho=[0.01, 0.01, 0.01]' --json " + (tmp / "tight.json").string());
  INFO(tight.output);
  REQUIRE(tight.status == 0);
  const nlohmann::json t = read_json(tmp / "tight.json");
  CHECK(t["rho_terminated_rate"] == 1.0);
  CHECK(t["mean_length"].get<double>() < 20.0);
  const std::string run_bounds = t["config_changes"][0]["run"];
  CHECK_THAT(run_bounds, Contains("0.4"));  // the run's 0.4 m, as TOML prints it

  // The run's own config is not rewritten.
  CHECK(file_text(config) == config_before);
}

TEST_CASE("eval --set on a run refuses what the policy depends on, and unknown keys",
          "[cli][integration]") {
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --set robot=unitree_h1",
                   {"--set robot=unitree_h1", "was trained for robot 'berkeley_humanoid'"});
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --set task=move-box",
                   {"--set task=move-box", "was trained for task 'soccer-kick'"});
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --set nope.key=1",
                   {"unknown config key 'nope.key'"});
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --set eval.seed=x",
                   {"eval.seed", "must be"});
  // A key given twice, or also by its own flag: which value ran would be ambiguous.
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --set eval.seed=5 --set eval.seed=6",
                   {"eval.seed is set twice"});
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --seed 7 --set eval.seed=5",
                   {"eval.seed is also set by its own flag"});
  check_fails_with("eval --run " + kBhKick + " --set eval.episodes=3 --episodes 1",
                   {"eval.episodes is also set by its own flag"});
  check_fails_with(
      "eval --run " + kBhKick + " --episodes 1 --rho-terminations --set eval.rho_terminations=true",
      {"eval.rho_terminations is also set by its own flag"});
  check_fails_with(
      "eval --run " + kBhKick + " --episodes 1 --contact-solver ogmp --set env.contact_solver=ogmp",
      {"env.contact_solver is also set by its own flag"});
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --robot unitree_h1",
                   {"--task and --robot go with --policy", "--set"});
}

TEST_CASE("eval --set works on the multi-policy baseline's shared config too",
          "[cli][integration]") {
  const ogmp::test::TempDir tmp("eval_overrides_mp");
  const std::string mp = ogmp::test::committed_run("multi-policy-soccer-kick-berkeley_humanoid");
  const auto r = run_ogmp("eval --run " + mp + " --episodes 1 --threads 1 --set eval.seed=3 " +
                          "--json " + (tmp / "mp.json").string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("Evaluating the multi-policy baseline with 1 change"));
  const nlohmann::json j = read_json(tmp / "mp.json");
  CHECK(j["seed"] == 3);
  CHECK(j["config_changes"][0]["key"] == "eval.seed");
  check_fails_with("eval --run " + mp + " --episodes 1 --set robot=unitree_g1",
                   {"the multi-policy baseline was trained for robot 'berkeley_humanoid'"});
}
