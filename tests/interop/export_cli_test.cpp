// `ogmp export`, `ogmp eval --policy` and `ogmp play --policy` as a user runs them: an exported
// committed run evaluates to the same table as the run itself on the same seed.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "tests/interop/onnx_builder.hpp"
#include "tests/tools/run_ogmp.hpp"

using Catch::Matchers::Contains;
using ogmp::test::run_ogmp;

namespace {

std::string results(const std::string& run) {
  return (std::filesystem::path(OGMP_SOURCE_DIR) / "results" / run).string();
}

// Exports `run`, then evaluates the run and the export with the same episodes, seed and
// `extra` flags (e.g. --physics).
void check_same_table(const std::string& run, const std::string& task_flags, int episodes, int seed,
                      const std::string& extra = "") {
  const auto dir = ogmp::test::unique_temp_dir("cli");
  const std::string onnx = (dir / "policy.onnx").string();
  ogmp::test::Result r = run_ogmp("export --run " + results(run) + " --out " + onnx);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(std::filesystem::exists(dir / "policy.json"));
  const std::string common =
      " --episodes " + std::to_string(episodes) + " --seed " + std::to_string(seed) + extra;
  const ogmp::test::Result from_run = run_ogmp("eval --run " + results(run) + common);
  const ogmp::test::Result from_onnx =
      run_ogmp("eval --policy " + onnx + " " + task_flags + common);
  INFO("run:\n" << from_run.output << "\nonnx:\n" << from_onnx.output);
  REQUIRE(from_run.status == 0);
  REQUIRE(from_onnx.status == 0);
  CHECK(from_run.output == from_onnx.output);
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST_CASE("ogmp export writes the model and its sidecar, and eval --policy prints the run's table",
          "[interop][integration]") {
  check_same_table("reach-avoid", "--task reach-avoid", 20, 3);
  const auto dir = ogmp::test::unique_temp_dir("sidecar");
  const ogmp::test::Result r =
      run_ogmp("export --run " + results("reach-avoid") + " --out " + (dir / "p.onnx").string());
  REQUIRE(r.status == 0);
  const nlohmann::json j = nlohmann::json::parse(ogmp::read_file(dir / "p.json"));
  CHECK(j["task"] == "reach-avoid");
  CHECK(j["policy"]["memory"] == "none");
  CHECK(j["policy"]["inputs"] == std::vector<std::string>{"obs"});
  CHECK(j["observation"].size() == 10);
  CHECK(j["observation"][0] == "robot_x");
  CHECK(j["control"]["control_dt"].get<double>() > 0);
  const ogmp::test::Result play =
      run_ogmp("play --policy " + (dir / "p.onnx").string() + " --task reach-avoid --record " +
               (dir / "rec.json").string());
  INFO(play.output);
  CHECK(play.status == 0);
  CHECK_THAT(play.output, Contains("Played reach-avoid"));
  CHECK(nlohmann::json::parse(ogmp::read_file(dir / "rec.json"))["policy"] ==
        (dir / "p.onnx").string());
  std::filesystem::remove_all(dir);
}

TEST_CASE("export and --policy refuse bad requests with a clear message",
          "[interop][integration]") {
  const auto dir = ogmp::test::unique_temp_dir("bad");
  ogmp::test::check_fails_with("export --run " + dir.string(), {"not a run directory"});
  ogmp::test::check_fails_with("eval --policy x.onnx", {"--policy needs --task"});
  ogmp::test::check_fails_with(
      "eval --policy x.onnx --task reach-avoid --run " + results("reach-avoid"),
      {"either --policy or --run"});
  ogmp::test::check_fails_with(
      "eval --policy " + (dir / "absent.onnx").string() + " --task reach-avoid",
      {"absent.onnx", "does not exist"});
  ogmp::test::check_fails_with("eval", {"--run is required", "--policy FILE.onnx"});
  ogmp::test::check_fails_with("play --policy x.onnx", {"--policy needs --task"});
  std::filesystem::remove_all(dir);
}

TEST_CASE(
    "the exported soccer-kick policy evaluates to the run's table and its sidecar describes the "
    "robot",
    "[interop][integration]") {
  const std::string run = "soccer-kick-berkeley_humanoid-offset-free-ball";
  // The run was trained on Bullet's contact solver (recorded before "ogmp" became the default);
  // an external policy runs on the task's defaults unless told.
  check_same_table(run,
                   "--task soccer-kick --robot berkeley_humanoid --set env.contact_solver=bullet",
                   20, 20261213);
  const auto dir = ogmp::test::unique_temp_dir("kick");
  REQUIRE(run_ogmp("export --run " + results(run) + " --out " + (dir / "p.onnx").string()).status ==
          0);
  const nlohmann::json j = nlohmann::json::parse(ogmp::read_file(dir / "p.json"));
  CHECK(j["robot"] == "berkeley_humanoid");
  CHECK(j["policy"]["memory"] == "lstm");
  CHECK(j["policy"]["inputs"] == std::vector<std::string>{"obs", "h_in", "c_in"});
  CHECK(j["observation"].size() == 41);
  CHECK(j["action"]["joint_names"].size() == 12);
  CHECK(j["action"]["action_scale"] == 0.5);
  CHECK(j["action"]["action_offset"] == j["action"]["default_joint_pos"]);
  CHECK(j["actuators"]["kp"].size() == 12);
  CHECK(j["control"]["decimation"] == 4);
  std::filesystem::remove_all(dir);
}

#ifdef OGMP_HAVE_MUJOCO_PHYSICS
TEST_CASE("an exported loco-manipulation policy evaluates with MuJoCo as its run does",
          "[interop][integration]") {
  check_same_table("soccer-kick-berkeley_humanoid-offset-free-ball",
                   "--task soccer-kick --robot berkeley_humanoid", 2, 5,
                   " --threads 1 --physics mujoco");
}
#endif
