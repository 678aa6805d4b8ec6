#include "engine_mujoco/mujoco_pool.hpp"

#include <mujoco/mujoco.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

#include "common/error.hpp"
#include "engine/pd_actuator.hpp"
#include "engine/state_bounds.hpp"
#include "engine_mujoco/mjcf_scene.hpp"
#include "engine_mujoco/mujoco_robot_check.hpp"

namespace ogmp::engine_mujoco {
namespace {

constexpr int kGrain = 4;
constexpr int8_t kRobot = 0, kObject = 1, kGround = 2;
// MuJoCo resets an mjData by itself when its state goes bad, and drops contacts or constraints
// beyond the model's room: either makes the world an unstable one (an engine reset).
constexpr int kBadStateWarnings[] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC,
                                     mjWARN_CONTACTFULL, mjWARN_CNSTRFULL};

// MuJoCo prints warnings and appends them to MUJOCO_LOG.TXT in the working directory; the pool
// reads them from mjData::warning instead (an automatic reset becomes an engine reset).
void quiet_warning(const char*) {}

void configure_mujoco_globals() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = &quiet_warning; });
}

Eigen::Matrix3d rotation(const double* wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
}

template <typename Row>
void put(Row&& row, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) row(k) = float(v[k]);
}

// engine/link_damping.hpp's body damping: f = -d m v at each robot body's centre of mass and
// tau = -d' I omega, world frame, into xfrc_applied (MuJoCo applies it at the centre of mass).
// body_inertia holds no armature (a joint's, in MuJoCo), as the Bullet side takes it out.
void damp_links(const mjModel* m, mjData* d, const std::vector<int>& bodies, double linear,
                double angular) {
  mjtNum velocity[6];  // angular, then linear, at the body's centre of mass, world axes
  for (const int b : bodies) {
    mj_objectVelocity(m, d, mjOBJ_BODY, b, velocity, 0);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->ximat + 9 * b);
    const Eigen::Vector3d omega(velocity[0], velocity[1], velocity[2]);
    const Eigen::Vector3d v(velocity[3], velocity[4], velocity[5]);
    const Eigen::Vector3d inertia(m->body_inertia + 3 * b);
    const Eigen::Vector3d torque = -angular * (R * inertia.asDiagonal() * R.transpose() * omega);
    const Eigen::Vector3d force = -linear * m->body_mass[b] * v;
    for (int k = 0; k < 3; ++k) {
      d->xfrc_applied[6 * b + k] = force[k];
      d->xfrc_applied[6 * b + 3 + k] = torque[k];
    }
  }
}

}  // namespace

struct MujocoPool::Handles : MujocoHandles {};

std::string MujocoPool::version() {
  return mj_versionString();
}

MujocoPool::MujocoPool(engine::SceneSpec scene, int num_envs, uint64_t seed, int first_env,
                       std::filesystem::path robot_mjcf)
    : scene_(std::move(scene)), num_envs_(num_envs), h_(std::make_unique<Handles>()) {
  if (!scene_.robot) throw Error("MujocoPool: the scene has no robot");
  if (num_envs < 1)
    throw Error("MujocoPool: num_envs must be at least 1, got " + std::to_string(num_envs));
  if (!(scene_.physics_dt > 0) || scene_.decimation < 1)
    throw Error("MujocoPool: physics_dt must be positive and decimation at least 1");
  if (scene_.fixed_base) throw Error("MujocoPool: a fixed base is not modelled");
  const engine::RobotModel& robot = *scene_.robot;
  if (robot.foot_bodies.size() > 32) throw Error("MujocoPool: at most 32 feet");
  if (robot_mjcf.empty()) robot_mjcf = robot_mjcf_path(robot.name);
  const std::string where = "MuJoCo physics: '" + robot_mjcf.string() + "'";
  mjcf_ = mjcf_scene(robot_mjcf, scene_);
  configure_mujoco_globals();

  // Compile from memory: a virtual file system of one file (mjVFS is large: on the heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "ogmp_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, int(mjcf_.size())) != 0)
    throw Error(where + ": could not hold the scene in MuJoCo's virtual file system");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf_.data(), mjcf_.size());
  char error[1000] = "";
  h_->model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (h_->model == nullptr) throw Error(where + ": " + error);
  const mjModel* m = h_->model;

  // The same robot: joints and limits, a free base, mass.
  num_joints_ = robot.num_joints();
  RobotJointMap joints = map_robot_joints(m, robot, where);
  qpos_adr_ = std::move(joints.qpos_adr);
  dof_adr_ = std::move(joints.dof_adr);
  const int base_body = m->jnt_bodyid[0];
  if (scene_.object) {
    object_body_ = mj_name2id(m, mjOBJ_BODY, kObjectBody);
    object_qpos_ = m->jnt_qposadr[m->body_jntadr[object_body_]];
    object_dof_ = m->jnt_dofadr[m->body_jntadr[object_body_]];
    object_com_ = scene_.object->urdf.bodies[0].inertial_frame.translation();
  }
  checked_robot_mass(m, robot, object_body_, where);
  if (scene_.link_damping && robot.damps_links()) {
    for (int b = 1; b < m->nbody; ++b)
      if (m->body_rootid[b] == base_body) damped_bodies_.push_back(b);
  }

  // What each geom is, for the contact flags: robot (a foot's or not), object, ground.
  std::vector<int> foot_of_mj_body(size_t(m->nbody), -1);
  for (size_t f = 0; f < robot.foot_bodies.size(); ++f) {
    const engine::Body& foot = robot.urdf.bodies[robot.foot_bodies[f]];
    const std::string joint = foot.joint >= 0 ? robot.urdf.joints[foot.joint].name : "";
    const int id = joint.empty() ? -1 : mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    if (id < 0)
      throw Error(where + ": no joint '" + joint + "' carries foot '" + robot.foot_links[f] + "'");
    foot_of_mj_body[size_t(m->jnt_bodyid[id])] = int(f);
  }
  const int ground = mj_name2id(m, mjOBJ_GEOM, kGroundGeom);
  geom_kind_.assign(size_t(m->ngeom), -1);
  geom_foot_.assign(size_t(m->ngeom), -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if (g == ground) {
      geom_kind_[size_t(g)] = kGround;
    } else if (body == object_body_) {
      geom_kind_[size_t(g)] = kObject;
    } else if (m->body_rootid[body] == base_body) {
      geom_kind_[size_t(g)] = kRobot;
      geom_foot_[size_t(g)] = int8_t(foot_of_mj_body[size_t(body)]);
    }
  }

  for (int i = 0; i < num_envs; ++i) {
    mjData* d = mj_makeData(m);
    if (d == nullptr) throw Error(where + ": mj_makeData failed (out of memory?)");
    h_->data.push_back(d);
  }
  rngs_.reserve(size_t(num_envs));
  for (int i = 0; i < num_envs; ++i)
    rngs_.push_back(Rng::stream(seed, StreamFamily::kEngine, uint64_t(first_env) + uint64_t(i)));
  engine::ResetPlacement default_placement;
  if (scene_.object) default_placement.position = scene_.object->default_position.cast<float>();
  placements_.assign(size_t(num_envs), default_placement);
  bad_warnings_.assign(size_t(num_envs), 0);
  state_.resize(num_envs, num_joints_, num_feet());
  clamped_targets_.setZero(num_envs, num_joints_);
  unstable_count_.setZero(num_envs);
  chatter_.assign(size_t(num_envs) * size_t(num_joints_), engine::ChatterTrace{});
  reset_all();
  counters_.resets = 0;  // the initial reset is construction, as WorldPool's
}

MujocoPool::~MujocoPool() = default;

void MujocoPool::reset_all() {
  reset(engine::EnvMask::Ones(num_envs_), placements_);
}

void MujocoPool::reset(const engine::EnvMask& mask,
                       std::span<const engine::ResetPlacement> placements) {
  if (mask.size() != num_envs_ || placements.size() != size_t(num_envs_)) {
    throw Error("MujocoPool::reset: mask and placements need one entry per env (" +
                std::to_string(num_envs_) + ")");
  }
  // Env i reads placements[i] and writes placements_[i] (the same element in reset_all).
  tbb::parallel_for(tbb::blocked_range<int>(0, num_envs_, kGrain),
                    [&](const tbb::blocked_range<int>& r) {
                      for (int i = r.begin(); i != r.end(); ++i) {
                        if (mask(i)) reset_env(i, placements[size_t(i)]);
                      }
                    });
  counters_.resets += uint64_t(mask.count());
}

// WorldPool::reset_env's draws and clamps, then a fresh mjData at that state.
void MujocoPool::reset_env(int i, engine::ResetPlacement placement) {
  const engine::RobotModel& robot = *scene_.robot;
  const mjModel* m = h_->model;
  mjData* d = h_->data[size_t(i)];
  Rng& rng = rngs_[size_t(i)];
  mj_resetData(m, d);
  for (int j = 0; j < num_joints_; ++j) {
    const double offset = scene_.joint_offset_range > 0
                              ? rng.uniform(-scene_.joint_offset_range, scene_.joint_offset_range)
                              : 0.0;
    d->qpos[qpos_adr_[j]] =
        std::clamp(robot.default_joint_pos(j) + offset, robot.joint_lower(j), robot.joint_upper(j));
  }
  const double base[7] = {0, 0, robot.spawn_height, 1, 0, 0, 0};
  std::copy(base, base + 7, d->qpos);
  // A free joint's first three velocities are the linear velocity in the world frame.
  for (int k = 0; k < 3; ++k) d->qvel[k] = double(placement.base_velocity[k]);
  if (object_body_ >= 0) {
    const Eigen::Vector3f& p = placement.position;
    const double half = 0.5 * double(placement.yaw);
    const double obj[7] = {p.x(), p.y(), p.z(), std::cos(half), 0, 0, std::sin(half)};
    std::copy(obj, obj + 7, d->qpos + object_qpos_);
  }
  placements_[size_t(i)] = placement;
  bad_warnings_[size_t(i)] = 0;
  write_state(i);
  state_.joint_torque.row(i).setZero();
  state_.joint_at_limit.row(i).setZero();
  state_.joint_chatter.row(i).setZero();
  for (int j = 0; j < num_joints_; ++j) chatter_[size_t(i) * size_t(num_joints_) + size_t(j)] = {};
  state_.foot_contact.row(i).setZero();
  state_.object_contact(i) = 0;
  state_.contact_onsets(i) = 0;
  state_.engine_reset(i) = 0;
}

void MujocoPool::step(const float* joint_targets) {
  const int N = num_envs_, J = num_joints_;
  for (int i = 0; i < N; ++i) {  // refuse before touching any world
    for (int j = 0; j < J; ++j) {
      if (!std::isfinite(joint_targets[size_t(i) * J + j])) {
        std::ostringstream msg;
        msg << "MujocoPool::step: non-finite joint target " << joint_targets[size_t(i) * J + j]
            << " for env " << i << ", joint '" << scene_.robot->joint_names[j] << "'";
        throw Error(msg.str());
      }
    }
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, N, kGrain), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i != r.end(); ++i) step_env(i, joint_targets + size_t(i) * J);
  });
  counters_.steps += 1;
  counters_.env_steps += uint64_t(N);
  counters_.substeps += uint64_t(N) * uint64_t(scene_.decimation);
  counters_.unstable_resets = uint64_t(unstable_count_.sum());
}

void MujocoPool::step_env(int i, const float* targets) {
  const mjModel* m = h_->model;
  mjData* d = h_->data[size_t(i)];
  const engine::RobotModel& robot = *scene_.robot;
  const float clamp = float(robot.action_clamp);
  float* clamped = clamped_targets_.row(i).data();
  for (int j = 0; j < num_joints_; ++j) clamped[j] = std::clamp(targets[j], -clamp, clamp);
  float* torque = state_.joint_torque.row(i).data();
  uint8_t* at_limit = state_.joint_at_limit.row(i).data();
  float* chatter = state_.joint_chatter.row(i).data();
  engine::ChatterTrace* trace = &chatter_[size_t(i) * size_t(num_joints_)];
  std::fill(chatter, chatter + num_joints_, 0.0f);
  const double drag = scene_.object ? scene_.object->drag_coefficient : 0.0;

  bool touching = state_.object_contact(i) != 0;
  int onsets = 0;
  uint32_t feet = 0;
  for (int s = 0; s < scene_.decimation; ++s) {
    for (int j = 0; j < num_joints_; ++j) {
      bool clipped = false;
      const double tau = engine::pd_torque(robot.actuators[j], clamped[j], d->qpos[qpos_adr_[j]],
                                           d->qvel[dof_adr_[j]], clipped);
      d->qfrc_applied[dof_adr_[j]] = tau;
      torque[j] = float(tau);
      at_limit[j] = clipped ? 1 : 0;
    }
    if (object_body_ >= 0 && drag > 0) {  // F = -c v|v| per horizontal axis of the COM velocity
      const Eigen::Matrix3d r = rotation(d->qpos + object_qpos_ + 3);
      const Eigen::Vector3d w = r * Eigen::Vector3d(d->qvel + object_dof_ + 3);
      const Eigen::Vector3d v = Eigen::Vector3d(d->qvel + object_dof_) + w.cross(r * object_com_);
      d->xfrc_applied[6 * object_body_ + 0] = -drag * v.x() * std::abs(v.x());
      d->xfrc_applied[6 * object_body_ + 1] = -drag * v.y() * std::abs(v.y());
    }
    if (damped_bodies_.empty()) {
      mj_step(m, d);
    } else {  // the damping needs this substep's body velocities: split the step around it
      mj_step1(m, d);
      damp_links(m, d, damped_bodies_, robot.link_linear_damping, robot.link_angular_damping);
      mj_step2(m, d);
    }
    for (int j = 0; j < num_joints_; ++j)
      chatter[j] += engine::chatter_step(float(d->qvel[dof_adr_[j]]), trace[j]);
    // The contacts this substep's collision found (before integrating), as Bullet's manifolds.
    bool robot_object = false;
    feet = 0;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.dist > kTouchDistance) continue;
      int a = con.geom1, b = con.geom2;
      if (geom_kind_[size_t(a)] != kRobot) std::swap(a, b);
      if (geom_kind_[size_t(a)] != kRobot) continue;  // object-ground
      if (geom_kind_[size_t(b)] == kObject) {
        robot_object = true;
      } else if (geom_kind_[size_t(b)] == kGround && geom_foot_[size_t(a)] >= 0) {
        feet |= 1u << geom_foot_[size_t(a)];
      }
    }
    onsets += robot_object && !touching;
    touching = robot_object;
  }
  for (int j = 0; j < num_joints_; ++j) chatter[j] /= float(scene_.decimation);
  write_state(i);
  for (int f = 0; f < num_feet(); ++f) state_.foot_contact(i, f) = (feet >> f) & 1u;
  state_.object_contact(i) = touching;
  state_.contact_onsets(i) = onsets;
  state_.engine_reset(i) = 0;

  int bad = 0;
  for (int w : kBadStateWarnings) bad += d->warning[w].number;
  if (bad != bad_warnings_[size_t(i)] || !is_sane(i)) {
    reset_env(i, placements_[size_t(i)]);
    state_.engine_reset(i) = 1;
    unstable_count_(i) += 1;
  }
}

// PoolState's frames from qpos/qvel: MuJoCo's free joint holds the body-frame origin (the
// URDF link origin: the MJCF's body frames are the link frames) and its velocity in world
// axes, and the angular velocity in body axes.
void MujocoPool::write_state(int i) {
  const mjData* d = h_->data[size_t(i)];
  const Eigen::Matrix3d r = rotation(d->qpos + 3);
  const Eigen::Vector3d v(d->qvel), w_local(d->qvel + 3);
  const Eigen::Vector3d w = r * w_local;
  put(state_.base_pos.row(i), Eigen::Vector3d(d->qpos));
  for (int k = 0; k < 4; ++k) state_.base_quat(i, k) = float(d->qpos[3 + k]);
  put(state_.base_lin_vel.row(i), v);
  put(state_.base_ang_vel.row(i), w);
  put(state_.base_lin_vel_local.row(i), r.transpose() * v);
  put(state_.base_ang_vel_local.row(i), w_local);
  put(state_.projected_gravity.row(i), r.transpose() * Eigen::Vector3d(0, 0, -1));
  for (int j = 0; j < num_joints_; ++j) {
    state_.joint_pos(i, j) = float(d->qpos[qpos_adr_[j]]);
    state_.joint_vel(i, j) = float(d->qvel[dof_adr_[j]]);
  }
  if (object_body_ >= 0) {
    const double* q = d->qpos + object_qpos_;
    const Eigen::Matrix3d ro = rotation(q + 3);
    const Eigen::Vector3d wo = ro * Eigen::Vector3d(d->qvel + object_dof_ + 3);
    put(state_.object_pos.row(i), Eigen::Vector3d(q));
    for (int k = 0; k < 4; ++k) state_.object_quat(i, k) = float(q[3 + k]);
    put(state_.object_lin_vel.row(i),
        Eigen::Vector3d(d->qvel + object_dof_) + wo.cross(ro * object_com_));
    put(state_.object_ang_vel.row(i), wo);
  }
}

bool MujocoPool::is_sane(int i) const {
  return engine::within_state_bounds(state_, scene_, i);
}

std::string MujocoPool::save_state() const {
  throw Error(
      "MuJoCo physics is for evaluation only: its worlds are not checkpointed (train on the "
      "Bullet pool)");
}

void MujocoPool::load_state(std::string_view) {
  throw Error(
      "MuJoCo physics is for evaluation only: it cannot resume a checkpoint's worlds (train on "
      "the Bullet pool)");
}

engine::PhysicsPoolFactory mujoco_pool_factory() {
  return [](engine::SceneSpec scene, int num_envs, uint64_t seed, int first_env) {
    return std::make_unique<MujocoPool>(std::move(scene), num_envs, seed, first_env);
  };
}

}  // namespace ogmp::engine_mujoco
