// `ogmp eval --sweep`: every kept checkpoint evaluated as `ogmp eval --checkpoint` would evaluate
// it alone (same seed, same figures), with its table, JSON, CSV and plot; flags that do not go
// with a sweep are refused.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "tests/tools/run_ogmp.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::test::check_fails_with;
using ogmp::test::read_json;
using ogmp::test::run_ogmp;

TEST_CASE("eval --sweep evaluates each kept checkpoint as eval --checkpoint does",
          "[cli][integration][sweep]") {
  const fs::path run = ogmp::test::scratch("sweep_run");
  fs::remove_all(run);
  auto r = run_ogmp("train --iterations 4 --envs 32 --seed 8 --threads 1 --no-eval --out " +
                    run.string() + " --set train.checkpoint_every=2");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const fs::path json = run / "sweep.json", csv = run / "sweep.csv", plots = run / "plots";
  r = run_ogmp("eval --run " + run.string() + " --sweep --episodes 12 --seed 21 --threads 1 " +
               "--json " + json.string() + " --csv " + csv.string() + " --plots " + plots.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("Sweeping 2 checkpoints") && Contains("[2/2] iteration 4") &&
                           Contains("<- best") && Contains("report it on a seed not used"));
  const nlohmann::json s = read_json(json);
  REQUIRE(s["checkpoints"].size() == 2);
  CHECK(s["checkpoints"][0]["iteration"] == 2);
  CHECK(s["checkpoints"][1]["iteration"] == 4);
  CHECK(s["episodes"] == 12);
  CHECK(s["seed"] == 21);
  CHECK(s.contains("best"));
  CHECK(fs::exists(plots / "checkpoint_sweep.svg"));
  CHECK(ogmp::read_file(csv).rfind("iteration,checkpoint,success_rate,", 0) == 0);

  // The same figures as one evaluation of that checkpoint on the same seed.
  const fs::path single = run / "single.json";
  r = run_ogmp("eval --run " + run.string() + " --checkpoint " +
               (run / "checkpoints" / "iter_000002.ckpt").string() +
               " --episodes 12 --seed 21 --threads 1 --json " + single.string());
  REQUIRE(r.status == 0);
  const nlohmann::json e = read_json(single);
  for (const char* key : {"success_rate", "mean_return", "mean_length", "collision_rate"}) {
    INFO(key);
    CHECK(s["checkpoints"][0][key] == e[key]);
  }

  // --every: iter_N with N a multiple, latest.ckpt where its iteration is not among them.
  r = run_ogmp("eval --run " + run.string() +
               " --sweep --every 4 --episodes 4 --threads 1 --json " + json.string());
  REQUIRE(r.status == 0);
  CHECK(read_json(json)["checkpoints"].size() == 1);

  // --set over the run's config: its episodes change every checkpoint's, and the change is kept.
  r = run_ogmp("eval --run " + run.string() + " --sweep --every 4 --set eval.episodes=3 " +
               "--threads 1 --json " + json.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const nlohmann::json changed = read_json(json);
  CHECK(changed["episodes"] == 3);
  REQUIRE(changed.contains("config_changes"));
  CHECK(changed["config_changes"][0]["key"] == "eval.episodes");
  CHECK(changed["config_changes"][0]["eval"] == "3");

  // Flags that do not go with a sweep.
  check_fails_with("eval --run " + run.string() + " --sweep --checkpoint " +
                       (run / "checkpoints" / "latest.ckpt").string(),
                   {"--sweep evaluates every kept checkpoint of one run"});
  check_fails_with("eval --sweep", {"--sweep evaluates every kept checkpoint of one run"});
  check_fails_with("eval --run " + run.string() + " --every 2",
                   {"--every and --csv go with --sweep"});
  check_fails_with("eval --run " + run.string() + " --csv x.csv", {"go with --sweep"});
  check_fails_with("eval --run " + run.string() + " --sweep --every 0", {"--every"});
  check_fails_with("eval --sweep --run " +
                       ogmp::test::committed_run("multi-policy-soccer-kick-berkeley_humanoid"),
                   {"is a multi-policy baseline; sweep each mode's run instead"});
  fs::remove_all(run);
}
