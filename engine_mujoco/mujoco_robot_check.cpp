#include "engine_mujoco/mujoco_robot_check.hpp"

#include <cmath>

#include "common/error.hpp"

namespace ogmp::engine_mujoco {

MujocoHandles::~MujocoHandles() {
  for (mjData* d : data) mj_deleteData(d);
  if (model) mj_deleteModel(model);
}

RobotJointMap map_robot_joints(const mjModel* m, const engine::RobotModel& robot,
                               const std::string& where) {
  RobotJointMap map;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const std::string& joint = robot.joint_names[j];
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    if (id < 0)
      throw Error(where + " has no joint '" + joint + "' (" + robot.toml_file + " actuates it)");
    const double lo = m->jnt_range[2 * id], hi = m->jnt_range[2 * id + 1];
    if (std::abs(lo - robot.joint_lower[j]) > 1e-6 || std::abs(hi - robot.joint_upper[j]) > 1e-6) {
      throw Error(where + ": joint '" + joint + "' range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "] differs from the URDF's [" +
                  std::to_string(robot.joint_lower[j]) + ", " +
                  std::to_string(robot.joint_upper[j]) + "]");
    }
    map.qpos_adr.push_back(m->jnt_qposadr[id]);
    map.dof_adr.push_back(m->jnt_dofadr[id]);
  }
  if (m->njnt < 1 || m->jnt_type[0] != mjJNT_FREE || m->jnt_qposadr[0] != 0)
    throw Error(where + ": the robot's base needs a free joint first");
  return map;
}

double checked_robot_mass(const mjModel* m, const engine::RobotModel& robot, int object_body,
                          const std::string& where) {
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += b == object_body ? 0.0 : m->body_mass[b];
  const double urdf_mass = robot.urdf.total_mass();
  if (std::abs(mass - urdf_mass) > 1e-3 * urdf_mass) {
    throw Error(where + ": robot mass " + std::to_string(mass) + " kg, the URDF's " +
                std::to_string(urdf_mass));
  }
  return mass;
}

}  // namespace ogmp::engine_mujoco
