// `ogmp inspect FILE.urdf [--json]`: what the engine makes of a URDF — links, joints, actuated
// DOF, total mass, and the collision shapes of each body after fixed joints are merged.
// `ogmp inspect --robot NAME [--json]`: a robot file's actuators and whether their explicit PD
// is stable at the tasks' physics step (engine/pd_stability.hpp).
// `ogmp inspect --run DIR | --checkpoint FILE [--json]`: a checkpoint's policy
// (tools/inspect_policy.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "common/error.hpp"
#include "engine/pd_stability.hpp"
#include "engine/robot_model.hpp"
#include "engine/urdf_import.hpp"
#include "rl/policy.hpp"
#include "tasks/loco_manipulation/loco_manipulation_settings.hpp"
#include "tasks/task_factory.hpp"
#include "tools/commands.hpp"
#include "tools/inspect_policy.hpp"

namespace ogmp::tools {
namespace {

using engine::UrdfModel;

nlohmann::json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

// Infinite limits (continuous joints) are written as null: JSON has no infinity.
nlohmann::json limit(double v, bool has) {
  return has ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json shape_json(const engine::CollisionShape& s) {
  nlohmann::json j;
  j["type"] = engine::shape_type_name(s.type);
  j["link"] = s.link;
  j["position"] = vec(s.pose.translation());
  switch (s.type) {
    case engine::ShapeType::kBox:
      j["size"] = vec(s.box_size);
      break;
    case engine::ShapeType::kCylinder:
      j["radius"] = s.radius;
      j["length"] = s.length;
      break;
    case engine::ShapeType::kSphere:
      j["radius"] = s.radius;
      break;
    case engine::ShapeType::kMesh:
      j["file"] = s.mesh_file;
      j["hull_vertices"] = s.hull_points.size();
      break;
  }
  return j;
}

nlohmann::json model_json(const UrdfModel& m) {
  nlohmann::json j;
  j["file"] = m.file;
  j["name"] = m.name;
  j["dof"] = m.dof();
  j["total_mass"] = m.total_mass();
  j["links"] = nlohmann::json::array();
  for (const engine::UrdfLink& l : m.links) {
    j["links"].push_back({{"name", l.name},
                          {"mass", l.mass},
                          {"com", vec(l.com)},
                          {"inertia_diagonal", vec(l.inertia.diagonal())},
                          {"collisions", l.num_collisions},
                          {"body", m.bodies[m.body_of_link(l.name)].name}});
  }
  j["joints"] = nlohmann::json::array();
  for (const engine::UrdfJoint& jt : m.joints) {
    const int index = m.actuated_index(jt.name);
    j["joints"].push_back(
        {{"name", jt.name},
         {"type", engine::joint_type_name(jt.type)},
         {"parent", jt.parent},
         {"child", jt.child},
         {"axis", vec(jt.axis)},
         {"lower", limit(jt.lower, jt.has_limits)},
         {"upper", limit(jt.upper, jt.has_limits)},
         {"effort", jt.effort},
         {"velocity", jt.velocity},
         {"actuated_index", index >= 0 ? nlohmann::json(index) : nlohmann::json(nullptr)}});
  }
  j["bodies"] = nlohmann::json::array();
  int num_shapes = 0;
  for (const engine::Body& b : m.bodies) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const engine::CollisionShape& s : b.shapes) shapes.push_back(shape_json(s));
    num_shapes += static_cast<int>(b.shapes.size());
    j["bodies"].push_back({{"name", b.name},
                           {"mass", b.mass},
                           {"merged_links", b.links},
                           {"principal_inertia", vec(b.principal_inertia)},
                           {"shapes", shapes}});
  }
  j["collision_shapes"] = num_shapes;
  return j;
}

void print_table(const UrdfModel& m) {
  std::printf("%s  (robot '%s')\n", m.file.c_str(), m.name.c_str());
  std::printf("  actuated DOF %d, total mass %.3f kg, %zu links, %zu joints, %zu rigid bodies\n\n",
              m.dof(), m.total_mass(), m.links.size(), m.joints.size(), m.bodies.size());
  std::printf("  %-3s %-26s %-10s %-22s %-22s %-18s %-17s %7s %6s\n", "#", "joint", "type",
              "parent", "child", "axis", "limits", "effort", "vel");
  for (const engine::UrdfJoint& jt : m.joints) {
    const int index = m.actuated_index(jt.name);
    char axis[64], limits[64];
    std::snprintf(axis, sizeof axis, "(%.3g %.3g %.3g)", jt.axis.x(), jt.axis.y(), jt.axis.z());
    if (jt.has_limits) {
      std::snprintf(limits, sizeof limits, "[%.3f, %.3f]", jt.lower, jt.upper);
    } else {
      std::snprintf(limits, sizeof limits, "-");
    }
    std::printf("  %-3s %-26s %-10s %-22s %-22s %-18s %-17s %7.1f %6.1f\n",
                index >= 0 ? std::to_string(index).c_str() : "-", jt.name.c_str(),
                engine::joint_type_name(jt.type), jt.parent.c_str(), jt.child.c_str(),
                jt.type == engine::JointType::kFixed ? "-" : axis, limits, jt.effort, jt.velocity);
  }
  std::printf("\n  %-26s %8s  %s\n", "body (merged links)", "mass", "collision shapes");
  for (const engine::Body& b : m.bodies) {
    std::string shapes;
    for (const engine::CollisionShape& s : b.shapes) {
      shapes += (shapes.empty() ? "" : ", ") + std::string(engine::shape_type_name(s.type));
    }
    std::string name = b.name;
    if (b.links.size() > 1) name += " (+" + std::to_string(b.links.size() - 1) + ")";
    std::printf("  %-26s %8.3f  %s\n", name.c_str(), b.mass,
                shapes.empty() ? "none" : shapes.c_str());
  }
}

// The robot's actuators and the explicit-PD bound with the base free and pinned, at the physics
// step the loco-manipulation tasks train at.
nlohmann::json robot_json(const std::string& robot, const std::string& profile) {
  engine::SceneSpec scene;
  scene.robot = engine::load_robot(robot, profile);
  scene = tasks::at_physics_clock(scene, tasks::load_task_config("soccer-kick"));
  const engine::RobotModel& r = *scene.robot;
  nlohmann::json j;
  j["robot"] = r.name;
  j["actuator_profile"] = r.actuator_profile;
  j["physics_dt"] = scene.physics_dt;
  j["link_damping"] = {{"linear", r.link_linear_damping}, {"angular", r.link_angular_damping}};
  j["actuators"] = nlohmann::json::array();
  for (int k = 0; k < r.num_joints(); ++k) {
    const engine::JointActuator& a = r.actuators[size_t(k)];
    j["actuators"].push_back({{"joint", r.joint_names[size_t(k)]},
                              {"kp", a.kp},
                              {"kd", a.kd},
                              {"effort", a.effort},
                              {"armature", a.armature}});
  }
  for (const bool fixed : {false, true}) {
    const engine::PdStability s = engine::explicit_pd_stability(scene, fixed);
    nlohmann::json mode = nlohmann::json::object(), own = nlohmann::json::object();
    for (size_t k = 0; k < s.joints.size(); ++k) {
      if (s.mode_share[k] >= 0.05) mode[s.joints[k]] = s.mode_share[k];
      own[s.joints[k]] = s.joint_lambda[k];
    }
    j[fixed ? "pd_stability_base_pinned" : "pd_stability_base_free"] = {
        {"lambda", s.lambda}, {"stable", s.lambda < 4.0}, {"mode", mode}, {"joint_lambda", own}};
  }
  return j;
}

void print_robot(const nlohmann::json& j) {
  std::printf("robot '%s', actuator profile '%s', physics step %.6f s\n\n",
              j["robot"].get<std::string>().c_str(),
              j["actuator_profile"].get<std::string>().c_str(), j["physics_dt"].get<double>());
  std::printf("  %-26s %8s %8s %8s %9s %9s %9s\n", "joint", "kp", "kd", "effort", "armature",
              "own free", "pinned");
  for (const auto& a : j["actuators"]) {
    const std::string joint = a["joint"];
    std::printf("  %-26s %8.2f %8.3f %8.1f %9.4f %9.2f %9.2f\n", joint.c_str(),
                a["kp"].get<double>(), a["kd"].get<double>(), a["effort"].get<double>(),
                a["armature"].get<double>(),
                j["pd_stability_base_free"]["joint_lambda"][joint].get<double>(),
                j["pd_stability_base_pinned"]["joint_lambda"][joint].get<double>());
  }
  std::printf(
      "\n  Explicit PD: largest eigenvalue of M^-1 (Kp dt^2 + 2 Kd dt) at the default pose; below "
      "4 stable,\n  from 4 on its mode chatters, the velocity flipping sign every substep.\n");
  for (const char* key : {"pd_stability_base_free", "pd_stability_base_pinned"}) {
    const nlohmann::json& s = j[key];
    std::string mode;
    for (const auto& [joint, share] : s["mode"].items()) mode += (mode.empty() ? "" : ", ") + joint;
    std::printf("  %-12s lambda %.2f  %s  (mode: %s)\n",
                std::string(key).find("free") != std::string::npos ? "base free" : "base pinned",
                s["lambda"].get<double>(), s["stable"].get<bool>() ? "stable" : "CHATTERS",
                mode.c_str());
  }
  const double linear = j["link_damping"]["linear"], angular = j["link_damping"]["angular"];
  if (linear > 0 || angular > 0) {
    std::printf(
        "\n  Body damping (where env.link_damping is true): linear %.3g /s, angular %.3g /s\n",
        linear, angular);
  }
}

}  // namespace

void add_inspect_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto robot = std::make_shared<std::string>();
  auto profile = std::make_shared<std::string>("default");
  auto run = std::make_shared<std::string>();
  auto checkpoint = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Show what the engine reads from a URDF, a robot file's actuators and their stability, or "
      "what a checkpoint's policy holds");
  cmd->add_option("file", *file, "URDF file");
  cmd->add_option("--robot", *robot,
                  "A robot (name or robot TOML) instead of a URDF: its actuators and whether their "
                  "explicit PD is stable at the tasks' physics step");
  cmd->add_option("--actuators", *profile, "With --robot: the actuator profile")
      ->capture_default_str();
  cmd->add_option("--run", *run,
                  "A run directory: its latest checkpoint's task, training state, network and "
                  "action std per joint");
  cmd->add_option("--checkpoint", *checkpoint, "A checkpoint file, as --run");
  cmd->add_flag("--json", *json,
                "Print JSON (URDF: dof, total_mass, links, joints, bodies; --robot: actuators, "
                "pd_stability_base_free, pd_stability_base_pinned; --run/--checkpoint: task, "
                "robot, iteration, env_steps, network, action_std, entropy)");
  cmd->callback([file, json, robot, profile, run, checkpoint] {
    const int given =
        int(!file->empty()) + int(!robot->empty()) + int(!run->empty()) + int(!checkpoint->empty());
    if (given != 1)
      throw Error("give one of a URDF file, --robot NAME, --run DIR or --checkpoint FILE");
    if (!run->empty() || !checkpoint->empty()) {
      if (*profile != "default") throw Error("--actuators goes with --robot");
      if (!run->empty() && !std::filesystem::is_directory(*run))
        throw Error("run directory '" + *run + "' does not exist");
      const std::filesystem::path file_path =
          run->empty() ? std::filesystem::path(*checkpoint) : rl::latest_checkpoint(*run);
      const nlohmann::json j = policy_summary(file_path);
      if (*json) {
        std::printf("%s\n", j.dump(2).c_str());
      } else {
        print_policy_summary(j);
      }
      return;
    }
    if (!robot->empty()) {
      const nlohmann::json j = robot_json(*robot, *profile);
      if (*json) {
        std::printf("%s\n", j.dump(2).c_str());
      } else {
        print_robot(j);
      }
      return;
    }
    if (*profile != "default") throw Error("--actuators goes with --robot");
    const UrdfModel model = engine::import_urdf(*file);
    if (*json) {
      std::printf("%s\n", model_json(model).dump(2).c_str());
    } else {
      print_table(model);
    }
  });
}

}  // namespace ogmp::tools
