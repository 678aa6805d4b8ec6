// `ogmp inspect --run DIR | --checkpoint FILE`: a checkpoint's task, training state, network
// and action std per joint, against what training wrote and hand-computed expectations.
#include <cmath>
#include <fstream>
#include <string>

#include "rl/checkpoint.hpp"
#include "tests/tools/run_ogmp.hpp"

// `ogmp inspect` is built where the engine is (tools/CMakeLists.txt).
#ifdef OGMP_HAVE_ENGINE

using ogmp::test::committed_run;
using ogmp::test::run_ogmp;
using ogmp::test::TempDir;

namespace {

nlohmann::json inspect_json(const std::string& args) {
  const ogmp::test::Result r = run_ogmp("inspect " + args + " --json");
  INFO(r.output);
  REQUIRE(r.status == 0);
  return nlohmann::json::parse(r.output);
}

// The last line's first field of a run's metrics.csv: the iteration its latest checkpoint holds.
long long last_iteration(const std::string& run) {
  std::ifstream in(run + "/metrics.csv");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return std::stoll(last.substr(0, last.find(',')));
}

}  // namespace

TEST_CASE("inspect --run reports an untrained policy's std and entropy exactly", "[integration]") {
  // One iteration at the smallest learning rate the schema allows, fixed: the log std moves by
  // ~1e-7 from its initial 0, so std = init_noise_std = 1 and the entropy of a 2-D unit Gaussian,
  // 2 (1/2 + ln(2 pi)/2) = 2.837877 nats.
  TempDir dir("inspect_policy");
  const std::string run = (dir / "run").string();
  const ogmp::test::Result trained =
      run_ogmp("train --task reach-avoid --envs 16 --iterations 1 --no-eval --out " + run +
               " --set ppo.learning_rate=1e-8 --set ppo.schedule=fixed");
  INFO(trained.output);
  REQUIRE(trained.status == 0);
  const nlohmann::json j = inspect_json("--run " + run);
  CHECK(j["task"] == "reach-avoid");
  CHECK(j["robot"] == "");
  CHECK(j["iteration"] == 1);
  CHECK(j["env_steps"] == 16 * 24);  // 16 envs x the task's 24 steps per iteration
  CHECK(j["network"]["memory"] == "none");
  CHECK(j["network"]["action_dim"] == 2);
  REQUIRE(j["action_std"].size() == 2);
  for (const auto& a : j["action_std"]) CHECK(a["std"].get<double>() == Approx(1.0).epsilon(1e-5));
  CHECK(j["action_std"][0]["name"] == "action 0");
  CHECK(j["entropy"].get<double>() == Approx(2 * (0.5 + 0.5 * std::log(2 * M_PI))).epsilon(1e-5));
  // --checkpoint on the file itself says the same.
  CHECK(inspect_json("--checkpoint " + run + "/checkpoints/latest.ckpt") == j);
}

TEST_CASE("inspect --run names a robot's joints and gains beside each std", "[integration]") {
  const std::string run = ogmp::test::bh_soccer_kick_run();
  const nlohmann::json j = inspect_json("--run " + run);
  CHECK(j["task"] == "soccer-kick");
  CHECK(j["robot"] == "berkeley_humanoid");
  CHECK(j["iteration"] == last_iteration(run));
  CHECK(j["network"]["memory"] == "lstm");
  CHECK(j["network"]["memory_hidden"] == 128);
  // The joints and gains are the robot file's, in action order (`inspect --robot`).
  const nlohmann::json robot = inspect_json("--robot berkeley_humanoid");
  REQUIRE(j["action_std"].size() == robot["actuators"].size());
  double entropy = 0;
  for (size_t k = 0; k < j["action_std"].size(); ++k) {
    const nlohmann::json& a = j["action_std"][k];
    CHECK(a["name"] == robot["actuators"][k]["joint"]);
    CHECK(a["kp"] == robot["actuators"][k]["kp"]);
    CHECK(a["std"].get<double>() > 0);
    CHECK(a["std"].get<double>() < 0.5);  // trained down from init_noise_std 0.5
    entropy += std::log(a["std"].get<double>()) + 0.5 + 0.5 * std::log(2 * M_PI);
  }
  CHECK(j["entropy"].get<double>() == Approx(entropy).epsilon(1e-6));
  // The table names the same.
  const ogmp::test::Result table = run_ogmp("inspect --run " + run);
  CHECK(table.status == 0);
  CHECK(table.output.find("iteration " + std::to_string(last_iteration(run))) != std::string::npos);
  CHECK(table.output.find(robot["actuators"][0]["joint"].get<std::string>()) != std::string::npos);
  CHECK(table.output.find("lstm 128 -> MLP [200, 100] -> 12 actions") != std::string::npos);
}

TEST_CASE("inspect --run gives the gains of the run's actuator profile, not the default's",
          "[integration]") {
  // G1 on the reference's G1_DC gains (the robot file's `reference` profile): legs 50, ankles 1,
  // where the default gains are 200 on both.
  TempDir dir("inspect_profile");
  const std::string run = (dir / "run").string();
  const ogmp::test::Result trained = run_ogmp(
      "train --task soccer-kick --robot unitree_g1 --envs 4 --iterations 1 --no-eval "
      "--threads 1 --set 'env.actuators=\"reference\"' --out " +
      run);
  INFO(trained.output);
  REQUIRE(trained.status == 0);
  const nlohmann::json j = inspect_json("--run " + run);
  const nlohmann::json robot = inspect_json("--robot unitree_g1");
  int checked = 0;
  for (const nlohmann::json& a : j["action_std"]) {
    const std::string name = a["name"];
    INFO(name);
    if (name == "left_knee_joint" || name == "right_hip_pitch_joint") {
      CHECK(a["kp"] == 50.0);
      ++checked;
    }
    if (name == "left_ankle_pitch_joint" || name == "right_ankle_roll_joint") {
      CHECK(a["kp"] == 1.0);
      ++checked;
    }
  }
  CHECK(checked == 4);
  for (const nlohmann::json& a : robot["actuators"])
    if (a["joint"] == "left_knee_joint") CHECK(a["kp"] == 200.0);  // the default profile's
}

TEST_CASE("inspect numbers the actions when the run's robot no longer loads", "[integration]") {
  // The committed BH checkpoint with its stored config naming a robot that has no file.
  TempDir dir("inspect_policy_robot");
  ogmp::rl::Checkpoint ck = ogmp::rl::Checkpoint::read(
      std::filesystem::path(ogmp::test::bh_soccer_kick_run()) / "checkpoints" / "latest.ckpt");
  std::string config = ck.get("config");
  const std::string key = "robot = 'berkeley_humanoid'";
  REQUIRE(config.find(key) != std::string::npos);
  config.replace(config.find(key), key.size(), "robot = 'nobot'");
  ck.put("config", config);
  const std::filesystem::path file = dir / "nobot.ckpt";
  ck.write(file);
  const ogmp::test::Result r = run_ogmp("inspect --checkpoint " + file.string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("warning: ") != std::string::npos);
  CHECK(r.output.find("nobot") != std::string::npos);
  CHECK(r.output.find("the actions are numbered, not named") != std::string::npos);
  CHECK(r.output.find("action 11 ") != std::string::npos);
  CHECK(r.output.find("robot 'nobot'") != std::string::npos);
}

TEST_CASE("inspect --run and --checkpoint refuse bad input with the path", "[integration]") {
  TempDir dir("inspect_policy_bad");
  ogmp::test::Result r = run_ogmp("inspect --run " + (dir / "nope").string());
  CHECK(r.status == 1);
  CHECK(r.output.find("run directory '" + (dir / "nope").string() + "' does not exist") !=
        std::string::npos);
  const std::string junk = (dir / "junk.ckpt").string();
  std::ofstream(junk) << "not a checkpoint";
  r = run_ogmp("inspect --checkpoint " + junk);
  CHECK(r.status == 1);
  CHECK(r.output.find("checkpoint '" + junk + "'") != std::string::npos);
  r = run_ogmp("inspect --checkpoint " + junk + " --run " + committed_run("reach-avoid"));
  CHECK(r.status == 1);
  CHECK(r.output.find("give one of a URDF file, --robot NAME, --run DIR or --checkpoint FILE") !=
        std::string::npos);
  r = run_ogmp("inspect --run " + committed_run("reach-avoid") + " --actuators soft");
  CHECK(r.status == 1);
  CHECK(r.output.find("--actuators goes with --robot") != std::string::npos);
}

#endif  // OGMP_HAVE_ENGINE
