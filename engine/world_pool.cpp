#include "engine/world_pool.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/memory_budget.hpp"
#include "engine/bullet_globals.hpp"
#include "engine/bullet_world.hpp"
#include "engine/collision_shapes.hpp"
#include "engine/state_bounds.hpp"

namespace ogmp::engine {
namespace {

// Envs per task: a substep costs tens of µs, so even one env amortises TBB's scheduling; a few
// per chunk keeps the task count low at 4096 envs.
constexpr int kGrain = 4;

template <typename Row>
void put(Row&& row, const btVector3& v) {
  row(0) = float(v.x());
  row(1) = float(v.y());
  row(2) = float(v.z());
}

template <typename Row>
void put_quat(Row&& row, const btQuaternion& q) {
  row(0) = float(q.w());
  row(1) = float(q.x());
  row(2) = float(q.y());
  row(3) = float(q.z());
}

btTransform yaw_pose(const Eigen::Vector3f& p, float yaw) {
  return btTransform(btQuaternion(btVector3(0, 0, 1), btScalar(yaw)),
                     btVector3(p.x(), p.y(), p.z()));
}

}  // namespace

void PoolState::resize(int N, int J, int F) {
  for (RowArray<3>* a :
       {&base_pos, &base_lin_vel, &base_ang_vel, &base_lin_vel_local, &base_ang_vel_local,
        &projected_gravity, &object_pos, &object_lin_vel, &object_ang_vel}) {
    a->setZero(N, 3);
  }
  base_quat.setZero(N, 4);
  object_quat.setZero(N, 4);
  joint_pos.setZero(N, J);
  joint_vel.setZero(N, J);
  joint_torque.setZero(N, J);
  joint_at_limit.setZero(N, J);
  joint_chatter.setZero(N, J);
  foot_contact.setZero(N, F);
  object_contact.setZero(N);
  contact_onsets.setZero(N);
  engine_reset.setZero(N);
}

WorldPool::WorldPool(SceneSpec scene, int num_envs, uint64_t seed, int first_env)
    : scene_(std::move(scene)), num_envs_(num_envs) {
  if (!scene_.robot) throw Error("WorldPool: the scene has no robot");
  if (num_envs < 1)
    throw Error("WorldPool: num_envs must be at least 1, got " + std::to_string(num_envs));
  if (!(scene_.physics_dt > 0) || scene_.decimation < 1) {
    throw Error("WorldPool: the scene's physics clock is unset or invalid (physics_dt = " +
                std::to_string(scene_.physics_dt) +
                " s, decimation = " + std::to_string(scene_.decimation) +
                "): set both, as a task's [env] physics_dt and decimation do");
  }
  if (scene_.robot->foot_bodies.size() > 32) throw Error("WorldPool: at most 32 feet");
  if (scene_.solver_iterations < 1)
    throw Error("WorldPool: solver_iterations must be at least 1, got " +
                std::to_string(scene_.solver_iterations));
  if (scene_.contact_processing_threshold && !(*scene_.contact_processing_threshold >= 0))
    throw Error("WorldPool: contact_processing_threshold must be >= 0 (m)");
  if (scene_.contact_solver != ContactSolverKind::kShared && scene_.shared_solver.reduction)
    throw Error(
        "WorldPool: contact reduction needs the \"ogmp\" contact solver (Bullet's stays as "
        "Bullet ships it)");
  if (scene_.contact_solver != ContactSolverKind::kShared && scene_.shared_solver.warm_start > 0)
    throw Error(
        "WorldPool: warm starting (shared_solver.warm_start) needs the \"ogmp\" contact solver "
        "(Bullet's stays as Bullet ships it)");
  // A Bullet world with one of the shipped robots takes 129-167 kB (docs/performance.md,
  // "Memory at 4096 envs"); 100 kB is a floor, so only a pool that surely cannot fit is refused.
  constexpr double kMinBytesPerEnv = 100e3;
  check_memory_estimate(kMinBytesPerEnv * num_envs, "the world pool (env.num_envs)",
                        std::to_string(num_envs) + " envs x at least 100 kB per Bullet world");
  configure_bullet_globals();  // before any worker steps a world
  num_joints_ = scene_.robot->num_joints();
  shapes_ = std::make_unique<SceneShapes>(scene_);
  worlds_.resize(num_envs);
  tbb::parallel_for(0, num_envs,
                    [&](int i) { worlds_[i] = std::make_unique<EnvWorld>(scene_, *shapes_); });
  rngs_.reserve(num_envs);
  for (int i = 0; i < num_envs; ++i)
    rngs_.push_back(Rng::stream(seed, StreamFamily::kEngine, uint64_t(first_env) + uint64_t(i)));
  ResetPlacement default_placement;
  if (scene_.object) default_placement.position = scene_.object->default_position.cast<float>();
  placements_.assign(num_envs, default_placement);
  state_.resize(num_envs, num_joints_, num_feet());
  clamped_targets_.setZero(num_envs, num_joints_);
  reset_q_.setZero(num_envs, std::max(num_joints_, 1));
  unstable_count_.setZero(num_envs);
  chatter_.assign(size_t(num_envs) * size_t(num_joints_), ChatterTrace{});
  reset_all();
  counters_.resets = 0;  // the initial reset is construction, not a reset
}

WorldPool::~WorldPool() = default;

void WorldPool::step(const RowArrayXXf& joint_targets) {
  if (joint_targets.rows() != num_envs_ || joint_targets.cols() != num_joints_) {
    std::ostringstream m;
    m << "WorldPool::step: joint targets must be (" << num_envs_ << " x " << num_joints_
      << "), got (" << joint_targets.rows() << " x " << joint_targets.cols() << ")";
    throw Error(m.str());
  }
  step(joint_targets.data());
}

void WorldPool::step(const float* joint_targets) {
  const int N = num_envs_, J = num_joints_;
  for (int i = 0; i < N; ++i) {  // refuse before touching any world
    for (int j = 0; j < J; ++j) {
      if (!std::isfinite(joint_targets[size_t(i) * J + j])) {
        std::ostringstream m;
        m << "WorldPool::step: non-finite joint target " << joint_targets[size_t(i) * J + j]
          << " for env " << i << ", joint '" << scene_.robot->joint_names[j] << "'";
        throw Error(m.str());
      }
    }
  }
  tbb::parallel_for(
      tbb::blocked_range<int>(0, N, kGrain),
      [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i != r.end(); ++i) step_env(i, joint_targets + size_t(i) * J);
      },
      partitioner_);
  // Counters in index order, after the parallel section: no atomics, same totals every run.
  counters_.steps += 1;
  counters_.env_steps += uint64_t(N);
  counters_.substeps += uint64_t(N) * uint64_t(scene_.decimation);
  counters_.unstable_resets = uint64_t(unstable_count_.sum());
}

void WorldPool::step_env(int i, const float* targets) {
  const float clamp = float(scene_.robot->action_clamp);
  float* clamped = clamped_targets_.row(i).data();
  for (int j = 0; j < num_joints_; ++j) clamped[j] = std::clamp(targets[j], -clamp, clamp);
  if (recording_) {
    std::vector<float>& log = stretches_[size_t(i)].targets;
    log.insert(log.end(), clamped, clamped + num_joints_);
  }
  advance_env(i, clamped);
  if (!is_sane(i)) {
    reset_env(i, placements_[i]);
    state_.engine_reset(i) = 1;
    unstable_count_(i) += 1;
  }
}

// One control step of env i towards already clamped targets: the substeps and the state rows.
void WorldPool::advance_env(int i, const float* clamped) {
  EnvWorld& world = *worlds_[i];
  float* torque = state_.joint_torque.row(i).data();
  uint8_t* at_limit = state_.joint_at_limit.row(i).data();
  float* chatter = state_.joint_chatter.row(i).data();
  ChatterTrace* trace = &chatter_[size_t(i) * size_t(num_joints_)];
  const btMultiBody& robot = world.robot();
  std::fill(chatter, chatter + num_joints_, 0.0f);

  bool touching = state_.object_contact(i) != 0;
  int onsets = 0;
  SubstepContacts contacts;
  for (int s = 0; s < scene_.decimation; ++s) {
    world.substep(clamped, torque, at_limit);
    for (int j = 0; j < num_joints_; ++j)
      chatter[j] += chatter_step(float(robot.getJointVel(j)), trace[j]);
    contacts = world.contacts();
    onsets += contacts.robot_object && !touching;
    touching = contacts.robot_object;
  }
  for (int j = 0; j < num_joints_; ++j) chatter[j] /= float(scene_.decimation);
  write_state(i);
  for (int f = 0; f < num_feet(); ++f) state_.foot_contact(i, f) = (contacts.feet >> f) & 1u;
  state_.object_contact(i) = touching;
  state_.contact_onsets(i) = onsets;
  state_.engine_reset(i) = 0;
}

void WorldPool::reset_all() {
  reset(EnvMask::Ones(num_envs_));
}

void WorldPool::reset(const EnvMask& mask) {
  reset(mask, placements_);
}

void WorldPool::reset(const EnvMask& mask, std::span<const ResetPlacement> placements) {
  if (mask.size() != num_envs_ || placements.size() != size_t(num_envs_)) {
    throw Error("WorldPool::reset: mask and placements need one entry per env (" +
                std::to_string(num_envs_) + ")");
  }
  tbb::parallel_for(
      tbb::blocked_range<int>(0, num_envs_, kGrain),
      [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i != r.end(); ++i) {
          if (mask(i)) reset_env(i, placements[i]);
        }
      },
      partitioner_);
  counters_.resets += uint64_t(mask.count());
}

void WorldPool::reset_env(int i, const ResetPlacement& placement) {
  const RobotModel& robot = *scene_.robot;
  Rng& rng = rngs_[i];
  double* q = reset_q_.row(i).data();
  for (int j = 0; j < num_joints_; ++j) {
    const double offset = scene_.joint_offset_range > 0
                              ? rng.uniform(-scene_.joint_offset_range, scene_.joint_offset_range)
                              : 0.0;
    q[j] =
        std::clamp(robot.default_joint_pos(j) + offset, robot.joint_lower(j), robot.joint_upper(j));
  }
  teleport(i, q, placement);
  if (recording_) {
    Stretch& stretch = stretches_[size_t(i)];
    stretch.reset_q.assign(q, q + num_joints_);
    stretch.placement = placement;
    worlds_[i]->overlapping_pairs(stretch.pairs);
    worlds_[i]->object_inertia_basis(stretch.inertia_basis);
    stretch.targets.clear();
  }
}

void WorldPool::teleport(int i, const double* q, const ResetPlacement& placement) {
  placements_[i] = placement;
  const btTransform base(btQuaternion::getIdentity(),
                         btVector3(0, 0, btScalar(scene_.robot->spawn_height)));
  const Eigen::Vector3f& v = placement.base_velocity;
  worlds_[i]->set_state(base, btVector3(v.x(), v.y(), v.z()), q,
                        yaw_pose(placement.position, placement.yaw));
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

void WorldPool::body_poses(int i, std::vector<FramePose>& out) const {
  const EnvWorld& world = *worlds_[i];
  out.resize(scene_.robot->urdf.bodies.size());
  for (size_t b = 0; b < out.size(); ++b) {
    const btTransform pose = world.body_pose(int(b));
    put(out[b].position, pose.getOrigin());
    put_quat(out[b].quat, pose.getRotation());
  }
}

void WorldPool::write_state(int i) {
  const EnvWorld& world = *worlds_[i];
  const btMultiBody& mb = world.robot();
  const btTransform base = world.base_link_pose();
  btVector3 v, w;
  world.base_velocity(v, w);
  const btMatrix3x3 world_to_base = base.getBasis().transpose();
  put(state_.base_pos.row(i), base.getOrigin());
  put_quat(state_.base_quat.row(i), base.getRotation());
  put(state_.base_lin_vel.row(i), v);
  put(state_.base_ang_vel.row(i), w);
  put(state_.base_lin_vel_local.row(i), world_to_base * v);
  put(state_.base_ang_vel_local.row(i), world_to_base * w);
  put(state_.projected_gravity.row(i), world_to_base * btVector3(0, 0, -1));
  for (int j = 0; j < num_joints_; ++j) {
    state_.joint_pos(i, j) = float(mb.getJointPos(j));
    state_.joint_vel(i, j) = float(mb.getJointVel(j));
  }
  if (const btRigidBody* object = world.object()) {
    const btTransform link_from_com = to_bt(scene_.object->urdf.bodies[0].inertial_frame);
    const btTransform pose = object->getWorldTransform() * link_from_com.inverse();
    put(state_.object_pos.row(i), pose.getOrigin());
    put_quat(state_.object_quat.row(i), pose.getRotation());
    put(state_.object_lin_vel.row(i), object->getLinearVelocity());
    put(state_.object_ang_vel.row(i), object->getAngularVelocity());
  }
}

bool WorldPool::is_sane(int i) const {
  return within_state_bounds(state_, scene_, i);
}

}  // namespace ogmp::engine
