#include "tasks/loco_manipulation/loco_manipulation_env.hpp"

#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/bytes.hpp"
#include "common/error.hpp"
#include "engine/scene.hpp"
#include "tasks/episode_start.hpp"
#include "tasks/loco_manipulation/reward_terms.hpp"
#include "tasks/loco_manipulation/single_mode.hpp"

namespace ogmp::tasks {
namespace {

using Clock = std::chrono::steady_clock;
using Rmd = oracle::ReachManipulateDetachOracle;
constexpr int kChunk = 128;

template <typename F>
void for_each_env(int n, F&& f) {
  tbb::parallel_for(
      tbb::blocked_range<int>(0, n, kChunk),
      [&](const tbb::blocked_range<int>& r) {
        for (int e = r.begin(); e < r.end(); ++e) f(e);
      },
      tbb::simple_partitioner());
}

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Column view (k x N) of a row-major (N x k) pool array: the same memory, env-major.
template <typename RowArr>
Eigen::Map<const Eigen::MatrixXf> cols(const RowArr& a) {
  return Eigen::Map<const Eigen::MatrixXf>(a.data(), a.cols(), a.rows());
}

}  // namespace

LocoManipulationEnv::LocoManipulationEnv(const LocoManipulationSettings& s)
    : s_(s), robot_(engine::load_robot(s.robot)), oracle_(s.oracle, s.num_envs) {
  const int n = s.num_envs;
  num_joints_ = robot_->num_joints();
  const int j = num_joints_;
  spec_.num_envs = n;
  spec_.obs_dim = 17 + 2 * j;
  spec_.action_dim = j;
  spec_.max_episode_steps = s.max_episode_steps;
  spec_.control_dt = static_cast<float>(s.physics_dt * s.decimation);
  spec_.reward_terms = {"base_position", "base_orientation", "base_linear_velocity", "base_angular_velocity",
                        "torque_magnitude", "torque_rate", "joint_velocity", "default_joint_position",
                        "preference", "object_proximity", "object_position", "object_velocity", "object_rest"};
  spec_.episode_metrics = {"success", "fall", "contacts", "reached_detach", "rho_terminated", "unstable"};
  spec_.mode_names = oracle_.automaton().graph().names();
  // Trace: what plots and `ogmp play` recordings show (the full pose, for replay).
  spec_.trace_names = {"robot_x", "robot_y", "base_z", "object_x", "object_y", "target_x", "target_y", "mode",
                       "base_qw", "base_qx", "base_qy", "base_qz", "object_z", "object_qw", "object_qx", "object_qy",
                       "object_qz"};
  for (const auto& name : robot_->joint_names) spec_.trace_names.push_back("q/" + name);
  // Observation rows by name, in write_observations()'s order.
  spec_.obs_names = {"base_z", "base_qw", "base_qx", "base_qy", "base_qz"};
  for (const auto& name : robot_->joint_names) spec_.obs_names.push_back("q/" + name);
  for (const char* name : {"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"}) spec_.obs_names.emplace_back(name);
  for (const auto& name : robot_->joint_names) spec_.obs_names.push_back("qdot/" + name);
  for (const char* name : {"object_minus_base_x", "object_minus_base_y", "target_minus_base_x", "target_minus_base_y",
                           "phase_sin", "phase_cos"}) {
    spec_.obs_names.emplace_back(name);
  }

  batch_.obs = Eigen::MatrixXf::Zero(spec_.obs_dim, n);
  batch_.reward = Eigen::VectorXf::Zero(n);
  batch_.reward_terms = Eigen::MatrixXf::Zero(kNumTerms, n);
  batch_.terminated = rl::Mask::Zero(n);
  batch_.truncated = rl::Mask::Zero(n);
  batch_.mode_from = batch_.mode_to = batch_.mode = Eigen::ArrayXi::Zero(n);
  batch_.episode_metrics = Eigen::MatrixXf::Zero(kNumMetrics, n);
  batch_.trace = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(spec_.trace_names.size()), n);
  rng_.resize(static_cast<size_t>(n));
  placements_.resize(static_cast<size_t>(n));
  targets_ = Eigen::MatrixXf::Zero(j, n);
  target_ = Eigen::MatrixXf::Zero(2, n);
  heading_ = Eigen::ArrayXf::Zero(n);
  robot_yaw_ = Eigen::ArrayXf::Zero(n);
  torque_prev_ = Eigen::MatrixXf::Zero(j, n);
  default_pos_ = robot_->default_joint_pos.cast<float>().array();
  episode_step_ = contacts_in_manipulate_ = Eigen::ArrayXi::Zero(n);
  done_ = engine::EnvMask::Zero(n);
  rho_violated_ = fell_ = handed_over_ = rl::Mask::Zero(n);
}

LocoManipulationEnv::~LocoManipulationEnv() = default;

void LocoManipulationEnv::set_evaluation(bool on) {
  if (on != evaluation_) pool_.reset();  // the joint randomisation differs: rebuild on reset
  evaluation_ = on;
}

void LocoManipulationEnv::build_pool() {
  engine::SceneSpec scene = engine::make_scene(s_.robot, s_.object, s_.terrain);
  scene.physics_dt = s_.physics_dt;
  scene.decimation = s_.decimation;
  const bool randomised_start = s_.single_mode == Rmd::kManipulate || s_.single_mode == Rmd::kDetach;
  scene.joint_offset_range = evaluation_         ? s_.eval_joint_offset
                             : randomised_start ? s_.single_mode_joint_offset
                                                : s_.train_joint_offset;
  pool_ = std::make_unique<engine::WorldPool>(std::move(scene), s_.num_envs, seed_);
}

oracle::RmdFeedback LocoManipulationEnv::feedback() const {
  const engine::PoolState& st = pool_->state();
  return {cols(st.base_pos), robot_yaw_, cols(st.object_pos), target_, heading_};
}

void LocoManipulationEnv::compute_robot_yaw() {
  const auto& q = pool_->state().base_quat;
  for (int e = 0; e < s_.num_envs; ++e) {
    const float w = q(e, 0), x = q(e, 1), y = q(e, 2), z = q(e, 3);
    robot_yaw_[e] = std::atan2(2.0f * (w * z + x * y), 1.0f - 2.0f * (y * y + z * z));
  }
}

void LocoManipulationEnv::begin_episodes(const engine::EnvMask& envs) {
  for (int e = 0; e < s_.num_envs; ++e) {
    if (!envs[e]) continue;
    Rng& r = rng_[static_cast<size_t>(e)];
    const float h = s_.heading_max > s_.heading_min ? static_cast<float>(r.uniform(s_.heading_min, s_.heading_max)) : s_.heading_min;
    heading_[e] = h;
    const Eigen::Vector2f dir(std::cos(h), std::sin(h));
    target_.col(e) = s_.target_distance * dir;
    auto& p = placements_[static_cast<size_t>(e)];
    p.position << s_.object_start * dir.x(), s_.object_start * dir.y(), s_.object_spawn_height;
    p.yaw = h;
    if (s_.single_mode > Rmd::kReach) place_for_single_mode(e, r, h);
    episode_step_[e] = 0;
    contacts_in_manipulate_[e] = 0;
    torque_prev_.col(e).setZero();
  }
  pool_->reset(envs, placements_);
  compute_robot_yaw();
  rl::Mask mask = envs.cast<uint8_t>();
  oracle_.begin(mask, feedback());
  ++resets_;
}

// The robot always starts at the origin facing +x (engine/world_pool.hpp), so its floating base
// is randomised relative to the task instead: the heading turns by U(-yaw, yaw) and object and
// target shift by U(-a, a) per axis. Manipulate: the object within the reach threshold ahead,
// the target as far beyond it as in the whole task. Detach: the robot on the target (soccer) or
// the box on it, the object within reach.
void LocoManipulationEnv::place_for_single_mode(int e, Rng& r, float heading) {
  const float yaw = static_cast<float>(r.uniform(-s_.single_mode_yaw_offset, s_.single_mode_yaw_offset));
  const float dx = static_cast<float>(r.uniform(-s_.single_mode_position_offset, s_.single_mode_position_offset));
  const float dy = static_cast<float>(r.uniform(-s_.single_mode_position_offset, s_.single_mode_position_offset));
  const float h = heading + yaw;
  heading_[e] = h;
  const Eigen::Vector2f dir(std::cos(h), std::sin(h)), shift(dx, dy);
  const Eigen::Vector2f object = 0.75f * s_.oracle.reach_threshold * dir + shift;
  auto& p = placements_[static_cast<size_t>(e)];
  p.position.head<2>() = object;
  p.yaw = h;
  if (s_.single_mode == Rmd::kManipulate) {
    target_.col(e) = object + (s_.target_distance - s_.object_start) * dir;
  } else if (s_.oracle.variant == oracle::DetachVariant::kBox) {
    target_.col(e) = object;
  } else {
    target_.col(e) = shift;
  }
}

// A single mode's episode ends when the oracle leaves the mode. A handoff is cut off like a
// time-out (its value bootstrapped), not failed; a drop to a lower rank is a termination.
void LocoManipulationEnv::end_single_mode_episodes(const Eigen::ArrayXi& mode_before) {
  const Eigen::ArrayXi& mode = oracle_.automaton().mode();
  for (int e = 0; e < s_.num_envs; ++e) {
    handed_over_[e] = 0;
    if (done_[e]) continue;
    const SingleModeEnd end = single_mode_end(s_.single_mode, s_.oracle.ranks, mode_before[e], mode[e]);
    if (end == SingleModeEnd::kStays) continue;
    handed_over_[e] = end == SingleModeEnd::kHandoff;
    (end == SingleModeEnd::kHandoff ? batch_.truncated : batch_.terminated)[e] = 1;
    done_[e] = true;
  }
}

void LocoManipulationEnv::reset(uint64_t seed) {
  if (!pool_ || seed != seed_) {
    seed_ = seed;
    build_pool();
  }
  seed_reset_streams(seed, rng_);
  begin_episodes(engine::EnvMask::Ones(s_.num_envs));
  if (s_.random_initial_episode_length && !evaluation_) {
    spread_first_timeouts(rng_, episode_step_, s_.max_episode_steps);
  }
  clear_step_outcome(batch_, oracle_.automaton().mode());
  write_observations();
}

void LocoManipulationEnv::step(const Eigen::MatrixXf& actions) {
  const int n = s_.num_envs;
  if (actions.rows() != num_joints_ || actions.cols() != n) {
    throw Error(s_.task + ": actions must be " + std::to_string(num_joints_) + " x " + std::to_string(n));
  }
  // Joint targets; non-finite ones are refused by the pool with the env and joint named.
  targets_ = actions * s_.action_scale;
  if (s_.action_offset_default) targets_.colwise() += default_pos_.matrix();
  auto t0 = Clock::now();
  pool_->step(targets_.data());
  physics_seconds_ += since(t0);

  t0 = Clock::now();
  const engine::PoolState& st = pool_->state();
  compute_robot_yaw();
  oracle_.advance_phase();
  const Eigen::MatrixXf& ref = oracle_.current_reference();
  const Eigen::ArrayXi& mode = oracle_.automaton().mode();
  oracle_.automaton().preference(preference_);
  const RewardWeights& w = s_.weights;
  const float tau_max = static_cast<float>(robot_->tau_max), qdot_max = static_cast<float>(robot_->qdot_max);
  const float reg = s_.regularize ? 1.0f : 0.0f;

  for_each_env(n, [&](int e) {
    const Eigen::Vector3f p = st.base_pos.row(e).transpose();
    const Eigen::Vector4f q = st.base_quat.row(e).transpose();
    const Eigen::Vector3f v = st.base_lin_vel.row(e).transpose();
    const Eigen::Vector3f omega = st.base_ang_vel.row(e).transpose();
    const Eigen::Vector3f obj = st.object_pos.row(e).transpose();
    const Eigen::Vector3f obj_v = st.object_lin_vel.row(e).transpose();
    const auto r = ref.col(e);
    const bool manipulating = mode[e] == Rmd::kManipulate, detaching = mode[e] >= Rmd::kDetach;
    Eigen::Vector4f q_ref = r.segment<4>(Rmd::kBaseQuat);
    if (s_.free_yaw_in_detach && detaching) {
      q_ref << std::cos(0.5f * robot_yaw_[e]), 0.0f, 0.0f, std::sin(0.5f * robot_yaw_[e]);
    }
    const auto tau = st.joint_torque.row(e).transpose();
    const auto qdot = st.joint_vel.row(e).transpose();
    const auto qpos = st.joint_pos.row(e).transpose();

    auto t = batch_.reward_terms.col(e);
    t[kBasePosition] = w.base_position * rewards::base_position(p, r.segment<3>(Rmd::kBasePos));
    t[kBaseOrientation] = w.base_orientation * rewards::base_orientation(q, q_ref);
    t[kBaseLinearVelocity] = w.base_linear_velocity * rewards::base_linear_velocity(v, r.segment<3>(Rmd::kBaseLinVel));
    t[kBaseAngularVelocity] = w.base_angular_velocity * rewards::base_angular_velocity(omega);
    t[kTorqueMagnitude] = reg * w.torque_magnitude * rewards::torque_magnitude(tau, tau_max);
    t[kTorqueRate] = reg * w.torque_rate * rewards::torque_rate(tau, torque_prev_.col(e).array(), tau_max);
    t[kJointVelocity] = reg * w.joint_velocity * rewards::joint_velocity(qdot, qdot_max);
    t[kDefaultJointPosition] = reg * w.default_joint_position * rewards::default_joint_deviation(qpos, default_pos_);
    t[kPreference] = w.preference * (preference_[e] < 0.0f ? 1.0f : 0.0f);  // the weight (-5) carries the sign
    t[kObjectProximity] = w.object_proximity * rewards::object_proximity(obj, p, s_.proximity_radius, manipulating);
    t[kObjectPosition] = w.object_position * rewards::object_position(obj, r.segment<3>(Rmd::kObjectPos), detaching);
    t[kObjectVelocity] = w.object_velocity * rewards::object_velocity(obj_v, r.segment<3>(Rmd::kObjectVel), detaching);
    t[kObjectRest] = w.object_rest * rewards::object_at_rest(obj_v, manipulating);
    batch_.reward[e] = t.sum();
    torque_prev_.col(e) = tau.matrix();

    // Terminations. rho bounds (paper eq. 2) per world axis; an axis with rho 0 is unchecked.
    bool outside = false;
    if (!evaluation_) {
      const Eigen::Vector3f base_err = (p - r.segment<3>(Rmd::kBasePos)).cwiseAbs();
      for (int a = 0; a < 3; ++a) outside |= s_.base_rho[a] > 0 && base_err[a] > s_.base_rho[a];
      if (detaching) {
        const Eigen::Vector2f obj_err = (obj.head<2>() - r.segment<2>(Rmd::kObjectPos)).cwiseAbs();
        for (int a = 0; a < 2; ++a) outside |= s_.object_rho[a] > 0 && obj_err[a] > s_.object_rho[a];
      }
    }
    const bool fell = p.z() < s_.fall_height;
    const bool unstable = st.engine_reset[e] != 0;
    if (manipulating) contacts_in_manipulate_[e] += st.contact_onsets[e];
    episode_step_[e] += 1;
    const bool terminated = outside || fell || unstable;
    const bool truncated = !terminated && episode_step_[e] >= s_.max_episode_steps;
    batch_.terminated[e] = terminated;
    batch_.truncated[e] = truncated;
    rho_violated_[e] = outside;
    fell_[e] = fell;
    done_[e] = terminated || truncated;

    auto tr = batch_.trace.col(e);
    tr.head<17>() << p.x(), p.y(), p.z(), obj.x(), obj.y(), target_(0, e), target_(1, e), static_cast<float>(mode[e]), q[0],
        q[1], q[2], q[3], obj.z(), st.object_quat(e, 0), st.object_quat(e, 1), st.object_quat(e, 2), st.object_quat(e, 3);
    tr.tail(num_joints_) = qpos.matrix();
  });

  batch_.mode_from = mode;
  oracle_.update(feedback());
  batch_.mode_to = oracle_.automaton().mode();
  if (s_.single_mode >= 0) end_single_mode_episodes(batch_.mode_from);

  if (done_.any()) {
    for (int e = 0; e < n; ++e) {
      if (!done_[e]) continue;
      const Eigen::Vector2f robot = st.base_pos.row(e).head<2>().transpose();
      const Eigen::Vector2f obj = st.object_pos.row(e).head<2>().transpose();
      const Eigen::Vector2f target = target_.col(e);
      const Eigen::Vector2f dir(std::cos(heading_[e]), std::sin(heading_[e]));
      const bool completed = batch_.truncated[e] != 0;
      // A reach or manipulate policy of the multi-policy baseline succeeds by handing over.
      const bool success = s_.single_mode == Rmd::kReach || s_.single_mode == Rmd::kManipulate
                               ? handed_over_[e] != 0
                               : episode_success(s_.oracle.variant, s_.success, robot, obj,
                                                 st.object_lin_vel.row(e).matrix().norm(), target, dir);
      auto m = batch_.episode_metrics.col(e);
      m[kSuccess] = completed && success ? 1.0f : 0.0f;
      m[kFall] = fell_[e] ? 1.0f : 0.0f;
      m[kContacts] = static_cast<float>(contacts_in_manipulate_[e]);
      m[kReachedDetach] = oracle_.automaton().max_rank()[e] >= s_.oracle.ranks[Rmd::kDetach] ? 1.0f : 0.0f;
      m[kRhoTerminated] = rho_violated_[e] ? 1.0f : 0.0f;
      m[kUnstable] = st.engine_reset[e] ? 1.0f : 0.0f;
    }
    begin_episodes(done_);
  }
  batch_.mode = oracle_.automaton().mode();
  write_observations();
  task_seconds_ += since(t0);
}

void LocoManipulationEnv::write_observations() {
  const engine::PoolState& st = pool_->state();
  const int j = num_joints_;
  const int h = s_.oracle.horizon_steps;
  const Eigen::ArrayXi& phase = oracle_.automaton().phase();
  for_each_env(s_.num_envs, [&](int e) {
    auto o = batch_.obs.col(e);
    o[0] = st.base_pos(e, 2);
    o.segment<4>(1) = st.base_quat.row(e).transpose();
    o.segment(5, j) = st.joint_pos.row(e).transpose();
    o.segment<3>(5 + j) = st.base_lin_vel.row(e).transpose();
    o.segment<3>(8 + j) = st.base_ang_vel.row(e).transpose();
    o.segment(11 + j, j) = st.joint_vel.row(e).transpose();
    o.segment<2>(11 + 2 * j) = (st.object_pos.row(e).head<2>() - st.base_pos.row(e).head<2>()).transpose();
    o.segment<2>(13 + 2 * j) = target_.col(e) - st.base_pos.row(e).head<2>().transpose().matrix();
    const float angle = 2.0f * static_cast<float>(M_PI) * static_cast<float>(phase[e]) / static_cast<float>(h);
    o[15 + 2 * j] = std::sin(angle);
    o[16 + 2 * j] = std::cos(angle);
  });
}

std::string LocoManipulationEnv::save_state() const {
  ByteWriter w;
  w.value(seed_).value(resets_).value(static_cast<uint8_t>(evaluation_));
  return std::move(w).str();
}

void LocoManipulationEnv::load_state(std::string_view bytes) {
  ByteReader r(bytes, s_.task + " env state");
  uint64_t seed = 0, resets = 0;
  uint8_t eval = 0;
  r.value(seed).value(resets).value(eval);
  evaluation_ = eval != 0;
  // Fresh episodes from a seed derived from the saved one, so a resumed run does not replay
  // the episodes it already saw.
  reset(splitmix64(seed ^ (resets * 0x9e3779b97f4a7c15ULL)));
}

}  // namespace ogmp::tasks
