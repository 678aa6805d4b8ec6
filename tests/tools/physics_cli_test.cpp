// `--physics`: an engine this build does not know is named with the known ones; training
// refuses MuJoCo (its checkpoints hold Bullet worlds); where MuJoCo is built, a committed run
// evaluates on it and prints the same table, and a task without worlds is refused.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/tools/run_ogmp.hpp"

namespace fs = std::filesystem;
using ogmp::test::check_fails_with;
using ogmp::test::run_ogmp;

namespace {

const std::string kBhKick = ogmp::test::bh_soccer_kick_run();

}  // namespace

TEST_CASE("eval and train name the engines that --physics knows, and training takes Bullet only",
          "[cli][bad_input]") {
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --physics foo",
                   {"--physics: unknown engine 'foo'", "known: bullet"});
  const ogmp::test::TempDir tmp("physics_cli");
  check_fails_with(
      "train --task soccer-kick --physics mujoco --iterations 1 --no-eval --out " +
          (tmp / "run").string(),
      {"--physics mujoco is for evaluation only", "ogmp eval --run DIR --physics mujoco"});
  CHECK_FALSE(fs::exists(tmp / "run"));
  check_fails_with("train --task reach-avoid --physics foo --out " + (tmp / "run2").string(),
                   {"unknown engine 'foo'"});
}

#ifdef OGMP_HAVE_MUJOCO_PHYSICS
TEST_CASE("a committed run evaluates with MuJoCo stepping its worlds", "[cli][integration]") {
  const ogmp::test::TempDir tmp("physics_eval");
  const fs::path json = tmp / "eval.json";
  const auto r = run_ogmp("eval --run " + kBhKick +
                          " --episodes 2 --threads 1 --physics mujoco --json " + json.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Matchers::Contains("Physics: MuJoCo 2.2.2"));
  CHECK_THAT(r.output, Catch::Matchers::Contains("success"));
  CHECK_THAT(r.output, Catch::Matchers::Contains("contacts"));
  const nlohmann::json j = ogmp::test::read_json(json);
  CHECK(j["physics"] == "MuJoCo 2.2.2");
  CHECK(j["episodes"] == 2);
  CHECK(j.contains("success_rate"));
  check_fails_with(
      "eval --run " + ogmp::test::committed_run("reach-avoid") + " --episodes 1 --physics mujoco",
      {"reach-avoid", "loco-manipulation tasks only"});
}
#else
TEST_CASE("eval with --physics mujoco says what this build lacks", "[cli][bad_input]") {
  check_fails_with("eval --run " + kBhKick + " --episodes 1 --physics mujoco",
                   {"built without MuJoCo", "libmujoco-dev"});
}
#endif
