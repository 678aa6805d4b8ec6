#pragma once
// A robot = its URDF kinematic tree + its robot TOML (assets/robots/<name>.toml): default pose,
// PD gains per joint group, effort limits, action clamp, nominal height, feet, reward
// normalisers. Immutable once loaded; shared by every env of a pool.
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/urdf_model.hpp"

namespace ogmp::engine {

// Explicit PD with optional DC-motor limits and friction, per joint (engine/pd_actuator.hpp): tau =
// clamp(Kp (q* - q) - Kd qdot, torque-speed box) - fs tanh(qdot / v_act) - fd qdot.
struct JointActuator {
  double kp = 0;
  double kd = 0;
  double effort = 0;            // |tau| limit (N·m); from the TOML group, else the URDF
  double velocity_limit = 0;    // rad/s, for the torque-speed curve; 0 = no curve
  double saturation = 0;        // DC-motor stall torque; 0 = no torque-speed curve
  double static_friction = 0;   // fs (N·m)
  double dynamic_friction = 0;  // fd (N·m·s/rad)
  double damping = 0;           // passive URDF <dynamics damping> (N·m·s/rad)
  double armature = 0;          // reflected rotor inertia (kg·m²), added to the child body
};

struct RobotModel {
  std::string name;  // the TOML's stem, e.g. "unitree_h1"
  std::string toml_file;
  // The URDF tree, with each joint's armature added to its child body's inertia about the
  // joint axis (so light distal links stay stable under explicit PD at 120 Hz: without it a
  // 0.2 kg foot under Kp 30 has omega*dt = 2.6, beyond explicit integration's limit of 2).
  UrdfModel urdf;
  std::vector<std::string> joint_names;      // actuated joints in body order (J)
  std::vector<JointActuator> actuators;      // (J)
  std::string actuator_profile = "default";  // which gains `actuators` holds (load_robot)
  Eigen::VectorXd default_joint_pos;         // (J) rad
  Eigen::VectorXd joint_lower, joint_upper;  // (J) position limits (±inf for continuous)
  double action_clamp = 0;                   // |q*| clamp (rad)
  double nominal_height = 0;                 // base z reference (m)
  double spawn_height = 0;                   // base z at reset (m)
  double tau_max = 0;                        // reward normalisers (docs/reference-settings.md)
  double qdot_max = 0;
  double friction = 0;  // contact friction of every robot collider
  // Body damping of every link and the base (1/s), Isaac Lab's `linear_damping` and
  // `angular_damping` of a rigid body: dv/dt = -linear v at the link's centre of mass, and
  // d(omega)/dt = -angular omega (engine/link_damping.hpp). 0 = none (the file's [link_damping]
  // table); a scene applies it only where SceneSpec::link_damping asks.
  double link_linear_damping = 0;
  double link_angular_damping = 0;
  bool damps_links() const { return link_linear_damping > 0 || link_angular_damping > 0; }
  std::vector<std::string> foot_links;
  std::vector<int> foot_bodies;  // body index of each foot link
  std::vector<std::string> hand_links;
  std::vector<int> hand_bodies;

  int num_joints() const { return urdf.dof(); }
};

// Loads assets/robots/<name>.toml (or a TOML path) and the URDF it names (relative to it).
// Throws ogmp::Error naming the file and key on any problem (unknown joint, a joint in no
// actuator group or in two, a foot link that does not exist, ...). `actuator_profile` other
// than "default" takes kp, kd and effort from the file's [actuator_profiles.<profile>] where it
// names a group and sets them (an unknown profile is an error naming the known ones).
std::shared_ptr<const RobotModel> load_robot(const std::string& name_or_toml,
                                             const std::string& actuator_profile = "default");

// The actuator profiles a robot file names ([actuator_profiles.<name>]), besides "default".
std::vector<std::string> actuator_profiles(const std::string& name_or_toml);

// The TOML path a robot name resolves to (a path is returned unchanged).
std::filesystem::path robot_toml_path(const std::string& name_or_toml);

}  // namespace ogmp::engine
