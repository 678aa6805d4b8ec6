// `ogmp inspect --json` on each robot asset reports its DOF and total mass; a bad URDF gives an
// `ogmp: error:` line naming the file and exits 1. `ogmp inspect --robot` reports the actuators
// and their explicit-PD bound.
#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "test_paths.hpp"

namespace {

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  const std::string command = std::string(OGMP_BIN_DIR) + "/ogmp " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST_CASE("ogmp inspect --json reports each robot's DOF and total mass", "[integration]") {
  const std::pair<const char*, std::pair<int, double>> robots[] = {
      {"hector_v1", {10, 11.689}},
      {"berkeley_humanoid", {12, 16.057}},
      {"unitree_g1", {23, 32.107}},
      {"unitree_h1", {19, 51.602}}};
  for (const auto& [name, expected] : robots) {
    INFO(name);
    const Result r = run("inspect --json " + ogmp::engine::test::robot_urdf(name));
    REQUIRE(r.status == 0);
    const nlohmann::json j = nlohmann::json::parse(r.output);
    CHECK(j["dof"] == expected.first);
    CHECK(j["total_mass"].get<double>() == Approx(expected.second).margin(0.002));
    CHECK(j["links"].is_array());
    CHECK(j["joints"].is_array());
    CHECK(j["joints"][0].contains("effort"));
  }
}

TEST_CASE("ogmp inspect on a bad URDF prints the error and exits 1", "[integration]") {
  const Result r = run("inspect " + ogmp::engine::test::data("bad_cycle.urdf"));
  CHECK(r.status == 1);
  CHECK(r.output.find("ogmp: error:") != std::string::npos);
  CHECK(r.output.find("bad_cycle.urdf") != std::string::npos);
}

TEST_CASE("ogmp inspect --robot reports the actuators and their explicit-PD bound",
          "[integration]") {
  Result r = run("inspect --robot unitree_g1 --json");
  REQUIRE(r.status == 0);
  nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j["actuators"].size() == 23);
  CHECK(j["actuators"][2]["joint"] == "left_hip_yaw_joint");
  CHECK(j["actuators"][2]["kd"].get<double>() == 1.0);
  CHECK(j["pd_stability_base_free"]["stable"] == true);
  CHECK(j["pd_stability_base_pinned"]["lambda"].get<double>() < 4.0);
  CHECK(j["link_damping"]["linear"].get<double>() == 1.0);  // the reference's body damping
  CHECK(j["link_damping"]["angular"].get<double>() == 1.0);
  r = run("inspect --robot unitree_g1");
  CHECK(r.output.find("Body damping (where env.link_damping is true): linear 1 /s, angular 1 /s") !=
        std::string::npos);
  // G1's damping of before the cut: the hip yaws, the waist and the pelvis chatter.
  r = run("inspect --robot unitree_g1 --actuators unbounded_damping --json");
  REQUIRE(r.status == 0);
  j = nlohmann::json::parse(r.output);
  CHECK(j["pd_stability_base_free"]["stable"] == false);
  CHECK(j["pd_stability_base_free"]["mode"].contains("left_hip_yaw_joint"));
  r = run("inspect --robot berkeley_humanoid");
  CHECK(r.status == 0);
  CHECK(r.output.find("CHATTERS  (mode: LL_FAA, LR_FAA)") != std::string::npos);
  CHECK(r.output.find("Body damping") == std::string::npos);  // none
  // Bad input: both or neither of a URDF and --robot, an unknown robot or profile.
  r = run("inspect");
  CHECK(r.status == 1);
  CHECK(r.output.find("give one of a URDF file, --robot NAME") != std::string::npos);
  r = run("inspect --robot unitree_g1 " + ogmp::engine::test::robot_urdf("unitree_g1"));
  CHECK(r.status == 1);
  r = run("inspect --robot nobot");
  CHECK(r.status == 1);
  CHECK(r.output.find("no robot file") != std::string::npos);
  r = run("inspect --robot unitree_g1 --actuators soft");
  CHECK(r.status == 1);
  CHECK(r.output.find("no actuator profile 'soft'") != std::string::npos);
}
