#include "engine/robot_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <optional>

#include "common/config.hpp"
#include "common/config_keys.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/name_pattern.hpp"
#include "engine/asset_files.hpp"
#include "engine/urdf_import.hpp"

namespace ogmp::engine {
namespace {

// Bounds of the robot file's numbers, far beyond any real robot's and below float's range
// (the world pool keeps gains, limits and targets as floats): a value past them is a typo.
constexpr double kMaxActuatorValue = 1e6;  // kp, kd, effort, saturation, frictions (SI units)
// Body damping (1/s): beyond 1 / dt (120 at the task clock) the explicit force would reverse a
// link's velocity within one substep.
constexpr double kMaxLinkDamping = 100.0;
constexpr double kMaxArmature = 100.0;  // kg m^2 (the shipped robots: 0.01)

std::vector<std::string> string_list(const Config& config, const std::string& key,
                                     const std::string& file) {
  std::vector<std::string> out;
  if (!config.has(key)) return out;
  const toml::array* array = config.table().at_path(key).as_array();
  if (array == nullptr) throw Error(file + ": '" + key + "' must be an array of strings");
  for (const toml::node& n : *array) {
    const auto s = n.value<std::string>();
    if (!s) throw Error(file + ": '" + key + "' must be an array of strings");
    out.push_back(*s);
  }
  return out;
}

// An actuator profile ([actuator_profiles.<name>.<group>]) replaces the gains of named groups,
// e.g. the reference implementation's gains for running its released policy, and may replace
// their effort limit where the motor's figure is in question (G1's ankles: the URDF's 35 N·m
// against the reference's 20). Friction and armature describe the motor and stay the file's.
void check_profile(const Config& config, const std::string& file, const std::string& profile) {
  if (profile.empty() || profile == "default") return;
  const std::string table = "actuator_profiles." + profile;
  if (!config.has(table)) {
    std::string known = "default";
    if (config.has("actuator_profiles"))
      for (const std::string& p : config.table_keys("actuator_profiles")) known += ", " + p;
    throw Error(file + ": no actuator profile '" + profile + "' (known: " + known + ")");
  }
  const std::vector<std::string> groups = config.table_keys("actuators");
  for (const std::string& group : config.table_keys(table)) {
    if (std::find(groups.begin(), groups.end(), group) == groups.end())
      throw Error(file + ": '" + table + "." + group + "' names no [actuators." + group +
                  "] group");
    for (const std::string& field : config.table_keys(table + "." + group))
      if (field != "kp" && field != "kd" && field != "effort")
        throw Error(file + ": '" + table + "." + group + "." + field +
                    "': a profile sets only kp, kd and effort");
  }
}

void read_actuators(const Config& config, const std::string& file, const std::string& profile,
                    RobotModel& robot) {
  check_profile(config, file, profile);
  const int J = robot.num_joints();
  robot.actuators.assign(J, JointActuator{});
  std::vector<std::string> group_of(J);
  for (const std::string& group : config.table_keys("actuators")) {
    const std::string key = "actuators." + group;
    const std::string override_key = "actuator_profiles." + profile + "." + group;
    // The key a field is read from: the profile's where it sets the field, else the group's.
    auto source = [&](const char* name) {
      const std::string k = override_key + "." + name;
      return (profile.empty() || profile == "default" || !config.has(k)) ? key + "." + name : k;
    };
    std::optional<NamePattern> pattern;
    try {
      pattern.emplace(config.string(key + ".joints"));
    } catch (const Error& e) {
      throw Error(file + ": '" + key + ".joints': " + e.what());
    }
    check_keys(config, file, key, {"joints", "kp", "kd"},
               {"effort", "saturation", "static_friction", "dynamic_friction", "armature"});
    JointActuator a;
    a.kp = config.real(source("kp"), 0, kMaxActuatorValue);
    a.kd = config.real(source("kd"), 0, kMaxActuatorValue);
    const std::string effort_key = source("effort");
    const bool has_effort = config.has(effort_key);
    if (has_effort) a.effort = config.real(effort_key, 0, kMaxActuatorValue);
    if (config.has(key + ".saturation"))
      a.saturation = config.real(key + ".saturation", 0, kMaxActuatorValue);
    if (config.has(key + ".static_friction"))
      a.static_friction = config.real(key + ".static_friction", 0, kMaxActuatorValue);
    if (config.has(key + ".dynamic_friction"))
      a.dynamic_friction = config.real(key + ".dynamic_friction", 0, kMaxActuatorValue);
    if (config.has(key + ".armature")) a.armature = config.real(key + ".armature", 0, kMaxArmature);
    int matched = 0;
    for (int j = 0; j < J; ++j) {
      if (!pattern->matches(robot.joint_names[j])) continue;
      if (!group_of[j].empty()) {
        throw Error(file + ": joint '" + robot.joint_names[j] + "' matches both actuator groups '" +
                    group_of[j] + "' and '" + group + "'");
      }
      group_of[j] = group;
      ++matched;
      const UrdfJoint& joint = robot.urdf.actuated(j);
      JointActuator& out = robot.actuators[j];
      out = a;
      if (!has_effort) out.effort = joint.effort;
      out.velocity_limit = joint.velocity;
      out.damping = joint.damping;
      if (out.effort <= 0) {
        throw Error(file + ": joint '" + joint.name + "' has no effort limit (set '" + key +
                    ".effort' or the URDF <limit effort>)");
      }
    }
    if (matched == 0) throw Error(file + ": '" + key + ".joints' matches no joint");
  }
  for (int j = 0; j < J; ++j) {
    if (group_of[j].empty()) {
      throw Error(file + ": joint '" + robot.joint_names[j] + "' is in no [actuators.*] group");
    }
  }
}

// A rotor of inertia `armature` spinning about the joint axis adds armature * a a^T to the
// child body's inertia (about any point: the term is rotational only). Exact for the joint's own
// coordinate; it also adds the rotor's inertia to the body's rotation about that axis driven by
// other joints, a small error next to the link inertias. Re-diagonalises the body.
void add_armature(UrdfModel& urdf, int j, double armature) {
  if (armature <= 0) return;
  Body& body = urdf.bodies[j + 1];
  const Eigen::Matrix3d R = body.inertial_frame.linear();
  const Eigen::Vector3d axis = urdf.actuated(j).axis;  // in the body (joint) frame
  const Eigen::Matrix3d I =
      R * body.principal_inertia.asDiagonal() * R.transpose() + armature * axis * axis.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  body.principal_inertia = eig.eigenvalues();
  body.inertial_frame.linear() = axes;
}

}  // namespace

std::filesystem::path robot_toml_path(const std::string& name_or_toml) {
  const std::filesystem::path p(name_or_toml);
  if (p.extension() == ".toml") return p;
  return asset_dir() / "robots" / (name_or_toml + ".toml");
}

std::vector<std::string> actuator_profiles(const std::string& name_or_toml) {
  const std::filesystem::path toml_path = robot_toml_path(name_or_toml);
  if (!std::filesystem::is_regular_file(toml_path))
    throw Error("robot '" + name_or_toml + "': no robot file '" + toml_path.string() + "'");
  const Config config = Config::from_file(toml_path);
  return config.has("actuator_profiles") ? config.table_keys("actuator_profiles")
                                         : std::vector<std::string>{};
}

std::shared_ptr<const RobotModel> load_robot(const std::string& name_or_toml,
                                             const std::string& actuator_profile) {
  const std::filesystem::path toml_path = robot_toml_path(name_or_toml);
  if (!std::filesystem::is_regular_file(toml_path)) {
    throw Error("robot '" + name_or_toml + "': no robot file '" + toml_path.string() + "'");
  }
  return robot_from_config(Config::from_file(toml_path), toml_path, actuator_profile);
}

std::shared_ptr<const RobotModel> robot_from_config(const Config& config,
                                                    const std::filesystem::path& toml_path,
                                                    const std::string& actuator_profile) {
  const std::string file = toml_path.string();

  check_keys(config, file, "",
             {"urdf", "nominal_height", "spawn_height", "action_clamp", "tau_max", "qdot_max",
              "friction", "actuators"},
             {"feet", "hands", "default_joint_pos", "actuator_profiles", "link_damping"});
  auto robot = std::make_shared<RobotModel>();
  robot->name = toml_path.stem().string();
  robot->toml_file = file;
  robot->urdf = import_urdf(toml_path.parent_path() / config.string("urdf"));
  const int J = robot->num_joints();
  for (int j = 0; j < J; ++j) robot->joint_names.push_back(robot->urdf.actuated(j).name);

  robot->nominal_height = config.real("nominal_height", 0.05, 5.0);
  robot->spawn_height = config.real("spawn_height", 0.05, 5.0);
  robot->action_clamp = config.real("action_clamp", 1e-3, 100.0);  // rad (or m) of target
  robot->tau_max = config.real("tau_max", 1e-9, kMaxActuatorValue);
  robot->qdot_max = config.real("qdot_max", 1e-9, kMaxActuatorValue);
  robot->friction = config.real("friction", 0.0, 100.0);
  if (config.has("link_damping")) {
    check_keys(config, file, "link_damping", {"linear", "angular"});
    robot->link_linear_damping = config.real("link_damping.linear", 0.0, kMaxLinkDamping);
    robot->link_angular_damping = config.real("link_damping.angular", 0.0, kMaxLinkDamping);
  }

  robot->default_joint_pos = Eigen::VectorXd::Zero(J);
  if (config.has("default_joint_pos")) {
    for (const std::string& joint : config.table_keys("default_joint_pos")) {
      const int j = robot->urdf.actuated_index(joint);
      if (j < 0) {
        throw Error(file + ": 'default_joint_pos." + joint + "' names no actuated joint of " +
                    robot->urdf.file);
      }
      const UrdfJoint& limits = robot->urdf.actuated(j);
      const double q0 = config.real("default_joint_pos." + joint, -100.0, 100.0);
      if (limits.has_limits && (q0 < limits.lower || q0 > limits.upper)) {
        throw Error(file + ": 'default_joint_pos." + joint + "' = " + std::to_string(q0) +
                    " is outside the joint's limits [" + std::to_string(limits.lower) + ", " +
                    std::to_string(limits.upper) + "] in " + robot->urdf.file);
      }
      robot->default_joint_pos(j) = q0;
    }
  }
  robot->joint_lower.resize(J);
  robot->joint_upper.resize(J);
  const double inf = std::numeric_limits<double>::infinity();
  for (int j = 0; j < J; ++j) {
    const UrdfJoint& joint = robot->urdf.actuated(j);
    robot->joint_lower(j) = joint.has_limits ? joint.lower : -inf;
    robot->joint_upper(j) = joint.has_limits ? joint.upper : inf;
  }
  read_actuators(config, file, actuator_profile, *robot);
  robot->actuator_profile = actuator_profile.empty() ? "default" : actuator_profile;
  for (int j = 0; j < J; ++j) add_armature(robot->urdf, j, robot->actuators[j].armature);

  robot->foot_links = string_list(config, "feet", file);
  robot->hand_links = string_list(config, "hands", file);
  auto bodies_of = [&](const std::vector<std::string>& links, const char* key) {
    std::vector<int> out;
    for (const std::string& l : links) {
      try {
        out.push_back(robot->urdf.body_of_link(l));
      } catch (const Error&) {
        throw Error(file + ": '" + key + "' names link '" + l + "', which " + robot->urdf.file +
                    " does not have");
      }
    }
    return out;
  };
  robot->foot_bodies = bodies_of(robot->foot_links, "feet");
  robot->hand_bodies = bodies_of(robot->hand_links, "hands");
  return robot;
}

}  // namespace ogmp::engine
