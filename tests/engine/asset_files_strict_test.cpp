// The robot, object and terrain TOML files are their own schema: a misspelt key, a missing
// one, a value that is not finite or out of its range, or an integer too large for TOML is
// refused when the file is read, naming the file and the key.
#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/robot_model.hpp"
#include "engine/scene.hpp"
#include "test_paths.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using namespace ogmp::engine;
using Catch::Matchers::Contains;

namespace {

// `text` with its first `from` replaced by `to` (the line must be there: the test would
// otherwise check nothing).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// A shipped asset file with its URDF named by absolute path, written into `dir` as `name`.
std::string asset_copy(const ogmp::test::TempDir& dir, const std::string& asset,
                       const std::string& name, const std::string& urdf,
                       const std::string& change_from = "", const std::string& change_to = "") {
  std::string text = read_file(std::string(OGMP_SOURCE_DIR) + "/assets/" + asset);
  if (!urdf.empty()) {
    const size_t at = text.find("urdf = \"");
    REQUIRE(at != std::string::npos);
    const size_t end = text.find('\n', at);
    text.replace(at, end - at,
                 "urdf = \"" + std::string(OGMP_SOURCE_DIR) + "/assets/" + urdf + "\"");
  }
  if (!change_from.empty()) text = replaced(text, change_from, change_to);
  const auto path = dir / name;
  write_file_atomic(path, text);
  return path.string();
}

std::string robot(const ogmp::test::TempDir& dir, const std::string& from, const std::string& to) {
  return asset_copy(dir, "robots/berkeley_humanoid.toml", "bh.toml",
                    "robots/berkeley_humanoid.urdf", from, to);
}

}  // namespace

TEST_CASE("the unchanged copies of the asset files load", "[assets][bad_input]") {
  const ogmp::test::TempDir dir("asset_copy");
  CHECK_NOTHROW(load_robot(robot(dir, "", "")));
  CHECK_NOTHROW(load_object(
      asset_copy(dir, "objects/soccer_ball.toml", "ball.toml", "objects/soccer_ball.urdf")));
  CHECK_NOTHROW(load_terrain(asset_copy(dir, "objects/slope.toml", "slope.toml", "")));
}

TEST_CASE("a robot file with a misspelt or missing key is refused naming the file and key",
          "[assets][bad_input]") {
  const ogmp::test::TempDir dir("robot_keys");
  CHECK_THROWS_WITH(load_robot(robot(dir, "qdot_max = ", "qdot_maxx = ")),
                    Contains("bh.toml") && Contains("unknown key 'qdot_maxx'"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "armature = 0.00559", "armture = 0.00559")),
                    Contains("bh.toml") && Contains("unknown key 'actuators.hip.armture'") &&
                        Contains("armature"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "tau_max = 100.0", "")),
                    Contains("missing key 'tau_max'") && Contains("bh.toml"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "urdf = ", "urdf_file = ")),
                    Contains("bh.toml") && Contains("unknown key 'urdf_file'"));
  // A joint pattern outside NamePattern's syntax (the fuzzer's: std::regex took > 10 s on it).
  CHECK_THROWS_WITH(
      load_robot(robot(dir, "joints = \"L[LR]_(HR|HAA)\"", "joints = \".**_(HR|HAA)\"")),
      Contains("bh.toml") && Contains("'actuators.hip.joints'") && Contains("nothing to repeat"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "joints = \"L[LR]_(HR|HAA)\"", "joints = \"L[LR_HR\"")),
                    Contains("bh.toml") && Contains("'[' without its ']'"));
}

TEST_CASE("a robot file with a non-finite or out-of-range number is refused naming the key",
          "[assets][bad_input]") {
  const ogmp::test::TempDir dir("robot_values");
  CHECK_THROWS_WITH(
      load_robot(robot(dir, "friction = 1.0", "friction = nan")),
      Contains("'friction' (from ") && Contains("bh.toml") && Contains("not a finite number"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "action_clamp = 2.05", "action_clamp = 1e300")),
                    Contains("'action_clamp'") && Contains("bh.toml") && Contains("at most 100"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "kp = 10.0", "kp = 1e30")),
                    Contains("'actuators.hip.kp'") && Contains("at most 1e+06"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "kd = 1.5", "kd = -inf")),
                    Contains("'actuators.hip.kd'") && Contains("not a finite number"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "armature = 0.00559", "armature = 1e9")),
                    Contains("'actuators.hip.armature'") && Contains("at most 100"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "effort = 20.0", "effort = -1.0")),
                    Contains("'actuators.hip.effort'") && Contains("at least 0"));
  // An integer beyond int64 is not TOML: the parser names the file and line.
  CHECK_THROWS_WITH(load_robot(robot(dir, "tau_max = 100.0", "tau_max = 99999999999999999999")),
                    Contains("bh.toml:"));
  // The knee bends one way only (LL_KFE's URDF limits are [0, ...]).
  CHECK_THROWS_WITH(load_robot(robot(dir, "LL_KFE = 0.983", "LL_KFE = -0.5")),
                    Contains("bh.toml") && Contains("'default_joint_pos.LL_KFE'") &&
                        Contains("outside the joint's limits"));
  CHECK_THROWS_WITH(load_robot(robot(dir, "LL_HR = -0.071", "LL_HR = 1e200")),
                    Contains("'default_joint_pos.LL_HR'") && Contains("at most 100"));
}

TEST_CASE("an object file with a bad key or value is refused naming the file and key",
          "[assets][bad_input]") {
  const ogmp::test::TempDir dir("object_values");
  auto ball = [&](const std::string& from, const std::string& to) {
    return asset_copy(dir, "objects/soccer_ball.toml", "ball.toml", "objects/soccer_ball.urdf",
                      from, to);
  };
  CHECK_THROWS_WITH(load_object(ball("drag_coefficient", "drag_coeficient")),
                    Contains("ball.toml") && Contains("unknown key 'drag_coeficient'"));
  CHECK_THROWS_WITH(load_object(ball("friction = 0.5", "")),
                    Contains("missing key 'friction'") && Contains("ball.toml"));
  CHECK_THROWS_WITH(
      load_object(ball("friction = 0.5", "friction = inf")),
      Contains("'friction'") && Contains("ball.toml") && Contains("not a finite number"));
  CHECK_THROWS_WITH(load_object(ball("restitution = 1.0", "restitution = 1.5")),
                    Contains("'restitution'") && Contains("at most 1"));
  CHECK_THROWS_WITH(load_object(ball("rolling_resistance = 0.0", "rolling_resistance = 2")),
                    Contains("'rolling_resistance'") && Contains("at most 1"));
  CHECK_THROWS_WITH(load_object(ball("rolling_resistance = 0.0", "rolling_friction = 0.1")),
                    Contains("ball.toml") && Contains("unknown key 'rolling_friction'"));
  CHECK_THROWS_WITH(
      load_object(asset_copy(dir, "objects/box_0p5m.toml", "box.toml", "objects/box_0p5m.urdf",
                             "restitution = 0.0", "restitution = 0.0\nrolling_resistance = 0.05")),
      Contains("box.toml") && Contains("'rolling_resistance' needs") && Contains("sphere"));
  CHECK_THROWS_WITH(load_object(ball("[1.0, 0.0, 0.07]", "[1.0, nan, 0.07]")),
                    Contains("'default_position'") && Contains("ball.toml"));
  CHECK_THROWS_WITH(
      load_object(ball("[1.0, 0.0, 0.07]", "[1e30, 0.0, 0.07]")),
      Contains("ball.toml") && Contains("'default_position'") && Contains("within 1000 m"));
  CHECK_THROWS_WITH(load_object(ball("[1.0, 0.0, 0.07]", "[1.0, 0.0]")),
                    Contains("ball.toml") && Contains("'default_position' must be [x, y, z]"));
}

TEST_CASE("a terrain file with a bad key or value is refused naming the file and key",
          "[assets][bad_input]") {
  const ogmp::test::TempDir dir("terrain_values");
  auto slope = [&](const std::string& from, const std::string& to) {
    return asset_copy(dir, "objects/slope.toml", "slope.toml", "", from, to);
  };
  CHECK_THROWS_WITH(
      load_terrain(slope("slope_length = 4.0", "slope_length = 1e9")),
      Contains("'slope_length'") && Contains("slope.toml") && Contains("at most 1000"));
  CHECK_THROWS_WITH(load_terrain(slope("slope_start = 2.0", "")),
                    Contains("missing key 'slope_start'") && Contains("slope.toml"));
  CHECK_THROWS_WITH(load_terrain(slope("friction = 1.0", "friction = 1e300")),
                    Contains("'friction'") && Contains("at most 100"));
  // A plane has no slope: a slope key there would be ignored, so it is refused.
  CHECK_THROWS_WITH(load_terrain(slope("type = \"slope\"", "type = \"plane\"")),
                    Contains("slope.toml") && Contains("unknown key 'plateau_length'") &&
                        Contains("(allowed: type, friction, restitution)"));
  CHECK_THROWS_WITH(load_terrain(slope("type = \"slope\"", "type = \"hill\"")),
                    Contains("'type'") && Contains("slope.toml"));
}
