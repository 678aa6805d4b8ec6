#include "bench/mujoco/mujoco_peer.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/pd_actuator.hpp"
#include "engine_mujoco/mujoco_robot_check.hpp"

namespace ogmp::bench {

struct MujocoPool::Handles : engine_mujoco::MujocoHandles {};

std::filesystem::path mujoco_model_path(const std::string& robot) {
  return asset_dir().parent_path() / "bench" / "mujoco" / (robot + ".xml");
}

MujocoPool::MujocoPool(const std::filesystem::path& mjcf, const engine::SceneSpec& scene,
                       int num_envs)
    : scene_(scene), h_(std::make_unique<Handles>()) {
  if (!std::filesystem::exists(mjcf))
    throw Error("MuJoCo peer: no MJCF '" + mjcf.string() + "' for this robot");
  if (num_envs < 1) throw Error("MuJoCo peer: the number of envs must be positive");
  char error[1000] = "";
  h_->model = mj_loadXML(mjcf.c_str(), nullptr, error, sizeof(error));
  if (h_->model == nullptr) throw Error("MuJoCo peer: '" + mjcf.string() + "': " + error);
  const mjModel* m = h_->model;
  const engine::RobotModel& robot = *scene.robot;
  const std::string where = "MuJoCo peer: '" + mjcf.string() + "'";

  // The same robot: joints, limits, a free base, mass, dt.
  const int J = robot.num_joints();
  engine_mujoco::RobotJointMap joints = engine_mujoco::map_robot_joints(m, robot, where);
  qpos_adr_ = std::move(joints.qpos_adr);
  dof_adr_ = std::move(joints.dof_adr);
  int hinges = 0;
  for (int i = 0; i < m->njnt; ++i) hinges += m->jnt_type[i] != mjJNT_FREE;
  if (hinges != J)
    throw Error(where + " has " + std::to_string(hinges) + " joints, the robot " +
                std::to_string(J));
  if (scene.object) {
    ball_body_ = mj_name2id(m, mjOBJ_BODY, "ball");
    if (ball_body_ < 0)
      throw Error(where + " has no body 'ball' for the scene's object '" + scene.object->name +
                  "'");
  }
  const double mass = engine_mujoco::checked_robot_mass(m, robot, ball_body_, where);
  if (std::abs(m->opt.timestep - scene.physics_dt) > 1e-9) {
    throw Error(where + ": timestep " + std::to_string(m->opt.timestep) + " s, the engine's " +
                std::to_string(scene.physics_dt));
  }
  facts_ = {mass, hinges, m->ngeom, m->opt.timestep, mj_versionString()};

  for (int i = 0; i < num_envs; ++i) {
    mjData* d = mj_makeData(m);
    if (d == nullptr) throw Error(where + ": mj_makeData failed (out of memory?)");
    h_->data.push_back(d);
  }
  reset_all();
}

MujocoPool::~MujocoPool() = default;

int MujocoPool::num_envs() const {
  return static_cast<int>(h_->data.size());
}

void MujocoPool::reset_all() {
  const mjModel* m = h_->model;
  const engine::RobotModel& robot = *scene_.robot;
  for (mjData* d : h_->data) {
    mj_resetData(m, d);
    const double base[7] = {0, 0, robot.spawn_height, 1, 0, 0, 0};
    for (int k = 0; k < 7; ++k) d->qpos[k] = base[k];
    for (int j = 0; j < robot.num_joints(); ++j) d->qpos[qpos_adr_[j]] = robot.default_joint_pos(j);
    if (ball_body_ >= 0) {
      const int adr = m->jnt_qposadr[m->body_jntadr[ball_body_]];
      const Eigen::Vector3d& pos = scene_.object->default_position;
      const double ball[7] = {pos.x(), pos.y(), pos.z(), 1, 0, 0, 0};
      for (int k = 0; k < 7; ++k) d->qpos[adr + k] = ball[k];
    }
    mj_forward(m, d);
  }
}

void MujocoPool::step(const float* targets) {
  const mjModel* m = h_->model;
  const engine::RobotModel& robot = *scene_.robot;
  const int J = robot.num_joints();
  const double drag = scene_.object ? scene_.object->drag_coefficient : 0.0;
  for (size_t i = 0; i < h_->data.size(); ++i) {
    mjData* d = h_->data[i];
    const float* q_star = targets + i * J;
    for (int k = 0; k < scene_.decimation; ++k) {
      // The engine's substep: PD (+ motor model and friction) from this substep's state.
      for (int j = 0; j < J; ++j) {
        d->qfrc_applied[dof_adr_[j]] = engine::pd_torque(
            robot.actuators[j], q_star[j], d->qpos[qpos_adr_[j]], d->qvel[dof_adr_[j]]);
      }
      if (ball_body_ >= 0 && drag > 0) {  // F = -c v|v| per horizontal axis, at the COM
        const int dof = m->jnt_dofadr[m->body_jntadr[ball_body_]];
        const double vx = d->qvel[dof], vy = d->qvel[dof + 1];
        d->xfrc_applied[6 * ball_body_ + 0] = -drag * vx * std::abs(vx);
        d->xfrc_applied[6 * ball_body_ + 1] = -drag * vy * std::abs(vy);
      }
      mj_step(m, d);
    }
  }
}

double MujocoPool::base_height(int env) const {
  return h_->data[static_cast<size_t>(env)]->qpos[2];
}

}  // namespace ogmp::bench
