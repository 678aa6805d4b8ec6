#include "bench/mujoco/mujoco_peer.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/pd_actuator.hpp"

namespace ogmp::bench {

// Owns the model and every env's data, so that a constructor that throws part-way (a check
// against the robot failing, mj_makeData running out of memory) frees what it made.
struct MujocoPool::Handles {
  mjModel* model = nullptr;
  std::vector<mjData*> data;
  Handles() = default;
  Handles(const Handles&) = delete;
  Handles& operator=(const Handles&) = delete;
  ~Handles() {
    for (mjData* d : data) mj_deleteData(d);
    if (model) mj_deleteModel(model);
  }
};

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

  // The same robot: joints, limits, mass, dt.
  const int J = robot.num_joints();
  for (int j = 0; j < J; ++j) {
    const std::string& name = robot.joint_names[j];
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0)
      throw Error(where + " has no joint '" + name + "' (" + robot.toml_file + " actuates it)");
    const double lo = m->jnt_range[2 * id], hi = m->jnt_range[2 * id + 1];
    if (std::abs(lo - robot.joint_lower[j]) > 1e-6 || std::abs(hi - robot.joint_upper[j]) > 1e-6) {
      throw Error(where + ": joint '" + name + "' range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "] differs from the URDF's [" +
                  std::to_string(robot.joint_lower[j]) + ", " +
                  std::to_string(robot.joint_upper[j]) + "]");
    }
    qpos_adr_.push_back(m->jnt_qposadr[id]);
    dof_adr_.push_back(m->jnt_dofadr[id]);
  }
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
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += b == ball_body_ ? 0.0 : m->body_mass[b];
  double urdf_mass = 0;
  for (const engine::Body& b : robot.urdf.bodies) urdf_mass += b.mass;
  if (std::abs(mass - urdf_mass) > 1e-3 * urdf_mass) {
    throw Error(where + ": robot mass " + std::to_string(mass) + " kg, the URDF's " +
                std::to_string(urdf_mass));
  }
  if (std::abs(m->opt.timestep - scene.physics_dt) > 1e-9) {
    throw Error(where + ": timestep " + std::to_string(m->opt.timestep) + " s, the engine's " +
                std::to_string(scene.physics_dt));
  }
  if (m->jnt_type[0] != mjJNT_FREE || m->jnt_qposadr[0] != 0)
    throw Error(where + ": the base needs a free joint first");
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
