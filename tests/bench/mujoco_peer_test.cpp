// The MuJoCo peer of `ogmp bench mujoco`: the shipped MJCFs describe the engine's robots (same
// joints, limits, mass, dt) and stand under the engine's PD at the default pose, as the Bullet
// pool does; an MJCF that differs from the robot in any checked fact is refused, naming the file
// and the fact.
#include "bench/mujoco/mujoco_peer.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/runs/bench_scene.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/scene.hpp"
#include "engine/world_pool.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::bench::MujocoPool;

namespace {

// The shipped MJCF with `from` replaced by `to` (exactly once), written to a scratch file.
fs::path mutated_mjcf(const std::string& robot, const std::string& from, const std::string& to,
                      const std::string& name) {
  std::string text = ogmp::read_file(ogmp::bench::mujoco_model_path(robot));
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  text.replace(at, from.size(), to);
  const fs::path out = ogmp::test::scratch("mjcf_test_" + name + ".xml");
  std::ofstream(out) << text;
  return out;
}

std::vector<float> default_targets(const ogmp::engine::SceneSpec& scene, int envs) {
  const ogmp::engine::RobotModel& robot = *scene.robot;
  std::vector<float> t(size_t(envs) * robot.num_joints());
  for (int e = 0; e < envs; ++e)
    for (int j = 0; j < robot.num_joints(); ++j)
      t[size_t(e) * robot.num_joints() + j] = float(robot.default_joint_pos(j));
  return t;
}

}  // namespace

TEST_CASE("the shipped MJCFs are the engine's robots and stand like them", "[bench][mujoco]") {
  for (const std::string robot : {"berkeley_humanoid", "hector_v1", "unitree_h1", "unitree_g1"}) {
    INFO(robot);
    const ogmp::engine::SceneSpec scene = ogmp::bench::bench_scene(robot, "soccer_ball");
    MujocoPool mujoco(ogmp::bench::mujoco_model_path(robot), scene, 2);
    double urdf_mass = 0;
    for (const auto& b : scene.robot->urdf.bodies) urdf_mass += b.mass;
    CHECK(mujoco.facts().num_joints == scene.robot->num_joints());
    CHECK(mujoco.facts().robot_mass == Approx(urdf_mass).epsilon(1e-3));
    CHECK(mujoco.facts().timestep == Approx(scene.physics_dt).epsilon(1e-9));

    // 3 s at the default pose: both engines hold the base near the nominal height, and within
    // a few centimetres of each other (the contact models differ; the robot does not).
    const int envs = 2, steps = 90;
    ogmp::engine::WorldPool pool(scene, envs, 1);
    const std::vector<float> targets = default_targets(scene, envs);
    for (int s = 0; s < steps; ++s) {
      mujoco.step(targets.data());
      pool.step(targets.data());
    }
    const double nominal = scene.robot->nominal_height;
    for (int e = 0; e < envs; ++e) {
      const double z_mujoco = mujoco.base_height(e);
      const double z_bullet = pool.state().base_pos(e, 2);
      CHECK(z_mujoco > 0.9 * nominal);
      CHECK(z_bullet > 0.9 * nominal);
      CHECK(std::abs(z_mujoco - z_bullet) < 0.03);
    }
  }
}

TEST_CASE("an MJCF that is not the robot is refused, naming the file and the fact",
          "[bench][mujoco][bad_input]") {
  const std::string robot = "berkeley_humanoid";
  const ogmp::engine::SceneSpec scene = ogmp::bench::bench_scene(robot, "soccer_ball");
  struct Case {
    std::string name, from, to, message;
  };
  const std::vector<Case> cases = {
      {"timestep", "timestep=\"0.008333333333333333\"", "timestep=\"0.01\"", "timestep 0.01"},
      {"joint", "name=\"LL_HFE\"", "name=\"LL_HIP\"", "has no joint 'LL_HFE'"},
      {"range", "name=\"LL_KFE\" axis=\"0 1 0\" range=\"0 2.094\"",
       "name=\"LL_KFE\" axis=\"0 1 0\" range=\"0 2.5\"", "range [0.000000, 2.500000] differs"},
      {"mass", "mass=\"5.378\"", "mass=\"6.378\"", "robot mass"},
      {"ball", "<body name=\"ball\"", "<body name=\"sphere\"", "no body 'ball'"},
      {"xml", "<worldbody>", "<worldbody", "mjcf_test_xml.xml"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const fs::path mjcf = mutated_mjcf(robot, c.from, c.to, c.name);
    CHECK_THROWS_WITH(MujocoPool(mjcf, scene, 1), Contains(mjcf.string()) && Contains(c.message));
    fs::remove(mjcf);
  }
  CHECK_THROWS_WITH(MujocoPool("/nonexistent/robot.xml", scene, 1),
                    Contains("no MJCF '/nonexistent/robot.xml'"));
  CHECK_THROWS_WITH(MujocoPool(ogmp::bench::mujoco_model_path(robot), scene, 0),
                    Contains("number of envs must be positive"));
  // The right file for the wrong robot: HECTOR's MJCF against the Berkeley Humanoid.
  CHECK_THROWS_WITH(MujocoPool(ogmp::bench::mujoco_model_path("hector_v1"), scene, 1),
                    Contains("hector_v1.xml") && Contains("has no joint"));
}
