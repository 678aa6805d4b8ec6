#include "tasks/loco_manipulation/loco_manipulation_settings.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "engine/robot_model.hpp"

namespace ogmp::tasks {
namespace {

constexpr double kDeg = M_PI / 180.0;

float f(const Config& c, const std::string& key, double min = -1e30, double max = 1e30) {
  return static_cast<float>(c.real(key, min, max));
}

template <int N>
Eigen::Matrix<float, N, 1> bounds(const Config& c, const std::string& key) {
  const auto v = c.reals(key);
  if (static_cast<int>(v.size()) != N) {
    throw Error("config key '" + key + "' (from " + c.origin(key) + ") must hold " +
                std::to_string(N) + " bounds");
  }
  Eigen::Matrix<float, N, 1> out;
  for (int i = 0; i < N; ++i) {
    if (v[static_cast<size_t>(i)] < 0 || v[static_cast<size_t>(i)] > 1e3)
      throw Error("config key '" + key + "' (from " + c.origin(key) +
                  ") must hold bounds in [0, 1000] (m)");
    out[i] = static_cast<float>(v[static_cast<size_t>(i)]);
  }
  return out;
}

struct PhysicsClock {
  double physics_dt;
  int decimation;
};

PhysicsClock physics_clock(const Config& c) {
  return {c.real("env.physics_dt", 1e-5, 0.1),
          static_cast<int>(c.integer("env.decimation", 1, 1000))};
}

}  // namespace

engine::SceneSpec at_physics_clock(engine::SceneSpec scene, const Config& config) {
  const PhysicsClock clock = physics_clock(config);
  scene.physics_dt = clock.physics_dt;
  scene.decimation = clock.decimation;
  return scene;
}

std::string actuator_profile(const Config& config, const std::string& robot) {
  const std::string profile = config.string("env.actuators");
  if (profile != "default" || config.boolean("env.damping_below_bound")) return profile;
  const std::vector<std::string> known = engine::actuator_profiles(robot);
  const bool has_earlier =
      std::find(known.begin(), known.end(), "unbounded_damping") != known.end();
  return has_earlier ? "unbounded_damping" : profile;
}

bool is_loco_manipulation_task(const std::string& task) {
  return task == "soccer-kick" || task == "soccer-stop" || task == "move-box" ||
         task == "move-box-slope";
}

LocoManipulationSettings LocoManipulationSettings::from_config(const Config& c) {
  LocoManipulationSettings s;
  s.task = c.string("task");
  s.robot = c.string("robot");
  const std::vector<std::string> robots = c.table_keys("robots");
  if (std::find(robots.begin(), robots.end(), s.robot) == robots.end()) {
    std::string list;
    for (const auto& r : robots) list += (list.empty() ? "" : ", ") + r;
    throw Error("task '" + s.task + "' has no settings for robot '" + s.robot + "' (from " +
                c.origin("robot") + "; known robots: " + list + ")");
  }
  const std::string r = "robots." + s.robot + ".";

  s.num_envs = static_cast<int>(c.integer("env.num_envs", 1, 1 << 20));
  const PhysicsClock clock = physics_clock(c);
  s.physics_dt = clock.physics_dt;
  s.decimation = clock.decimation;
  s.contact_solver = engine::parse_contact_solver(
      c.choice("env.contact_solver", {"bullet", "ogmp"}), "config key 'env.contact_solver'");
  s.solver_iterations = static_cast<int>(c.integer("env.solver_iterations", 1, 1000));
  s.shared_solver.reduction = c.boolean("env.contact_reduction");
  s.link_damping = c.boolean("env.link_damping");
  if (s.contact_solver != engine::ContactSolverKind::kShared && s.shared_solver.reduction) {
    throw Error("config key 'env.contact_reduction' (from " + c.origin("env.contact_reduction") +
                ") needs env.contact_solver = \"ogmp\" (from " + c.origin("env.contact_solver") +
                "): Bullet's own solver stays as Bullet ships it");
  }
  s.terrain = c.string("env.terrain");
  s.actuators = actuator_profile(c, s.robot);
  const auto heading = c.reals("env.heading_range_deg");
  if (heading.size() != 2 || heading[1] < heading[0] || heading[0] < -720 || heading[1] > 720) {
    throw Error("config key 'env.heading_range_deg' (from " + c.origin("env.heading_range_deg") +
                ") must be [min, max] within [-720, 720]");
  }
  s.heading_min = static_cast<float>(heading[0] * kDeg);
  s.heading_max = static_cast<float>(heading[1] * kDeg);
  s.action_scale = f(c, "env.action_scale", 1e-6);
  s.action_offset_default = c.boolean("env.action_offset_default");
  s.train_joint_offset = c.real("env.train_joint_offset", 0.0, 1.0);
  s.eval_joint_offset = c.real("env.eval_joint_offset", 0.0, 1.0);
  s.eval_rho_terminations = c.boolean("eval.rho_terminations");
  s.random_initial_episode_length = c.boolean("env.random_initial_episode_length");
  const std::string single = c.choice("env.single_mode", {"none", "reach", "manipulate", "detach"});
  s.single_mode = single == "none" ? -1 : single == "reach" ? 0 : single == "manipulate" ? 1 : 2;
  s.single_mode_joint_offset = c.real("env.single_mode_joint_offset", 0.0, 1.0);
  const auto base_offset = c.reals("env.single_mode_base_offset");
  if (base_offset.size() != 2 || base_offset[0] < 0 || base_offset[0] > 1 || base_offset[1] < 0 ||
      base_offset[1] > M_PI) {
    throw Error("config key 'env.single_mode_base_offset' (from " +
                c.origin("env.single_mode_base_offset") +
                ") must be [position in m, 0..1, yaw in rad, 0..pi]");
  }
  s.single_mode_position_offset = static_cast<float>(base_offset[0]);
  s.single_mode_yaw_offset = static_cast<float>(base_offset[1]);
  auto speed_range = [&c](const std::string& key) {
    const auto v = c.reals(key);
    if (v.size() != 2 || !(v[0] >= 0) || !(v[1] >= v[0]) || v[1] > 2) {
      throw Error("config key '" + key + "' (from " + c.origin(key) +
                  ") must be [lo, hi], 0 <= lo <= hi <= 2 (fractions of the reference speed)");
    }
    return Eigen::Vector2f(float(v[0]), float(v[1]));
  };
  s.single_mode_base_speed = speed_range("env.single_mode_base_speed");
  s.single_mode_detach_base_speed = speed_range("env.single_mode_detach_base_speed");

  s.object = c.string(r + "object");
  s.object_start = f(c, r + "object_start", 0.0);
  s.target_distance = f(c, r + "target_distance", 0.0);
  s.object_spawn_height = f(c, r + "object_spawn_height", 0.0);
  const double episode_s = c.real(r + "episode_length_s", 0.1,
                                  3600.0);  // an hour: far above any task, far below int steps
  s.max_episode_steps = static_cast<int>(std::lround(episode_s / (s.physics_dt * s.decimation)));
  s.regularize = c.boolean(r + "regularize");
  s.fall_height = f(c, r + "fall_height", 0.0);
  s.proximity_radius = f(c, r + "proximity_radius", 0.0);

  oracle::RmdParams& o = s.oracle;
  const std::string variant = c.choice("oracle.variant", {"kick", "stop", "box"});
  o.variant = variant == "kick"   ? oracle::DetachVariant::kKick
              : variant == "stop" ? oracle::DetachVariant::kStop
                                  : oracle::DetachVariant::kBox;
  s.free_yaw_in_detach = o.variant == oracle::DetachVariant::kBox;
  o.reach_threshold = f(c, r + "reach_threshold", 1e-6);
  o.detach_threshold = f(c, "oracle.detach_threshold", 1e-6);
  o.speed = f(c, r + "speed", 0.0);
  o.kick_speed = f(c, "oracle.kick_speed", 0.0);
  o.nominal_height = f(c, r + "nominal_height", 1e-3);
  o.object_height = f(c, r + "object_height", 0.0);
  o.horizon_s = f(c, "oracle.horizon_s", 1e-3);
  o.horizon_steps = static_cast<int>(c.integer("oracle.horizon_steps", 1, 100000));
  const auto ranks = c.integers("oracle.ranks", 0, 1000);  // ranks only order the modes
  if (ranks.size() != 3)
    throw Error("config key 'oracle.ranks' (from " + c.origin("oracle.ranks") +
                ") must hold 3 ranks");
  for (int i = 0; i < 3; ++i) o.ranks[i] = static_cast<int>(ranks[static_cast<size_t>(i)]);

  s.weights = read_weights(c, loco_manipulation::kRewardTerms, s.regularize);

  s.base_rho = bounds<3>(c, "termination.base_rho");
  // Empty (the default): detach keeps base_rho's bounds, as the reference implementation does.
  s.base_rho_detach = c.reals("termination.base_rho_detach").empty()
                          ? s.base_rho
                          : bounds<3>(c, "termination.base_rho_detach");
  s.object_rho = bounds<2>(c, "termination.object_rho");
  s.success.detach_threshold = o.detach_threshold;
  s.success.kick_distance = f(c, "success.kick_distance", 0.0);
  s.success.stop_radius = f(c, "success.stop_radius", 0.0);
  s.success.stop_speed = f(c, "success.stop_speed", 0.0);
  if (s.target_distance <= s.object_start && o.variant != oracle::DetachVariant::kBox) {
    throw Error("robots." + s.robot + ": target_distance must exceed object_start");
  }
  return s;
}

}  // namespace ogmp::tasks
