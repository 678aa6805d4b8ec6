#include "tasks/loco_manipulation/loco_manipulation_env.hpp"

#include <cmath>
#include <type_traits>

#include "common/bytes.hpp"
#include "common/error.hpp"
#include "common/rng_states.hpp"
#include "engine/scene.hpp"
#include "oracle/rho_bound.hpp"
#include "tasks/episode_start.hpp"
#include "tasks/loco_manipulation/single_mode.hpp"

namespace ogmp::tasks {
namespace {

using Rmd = oracle::ReachManipulateDetachOracle;
namespace lm = loco_manipulation;
constexpr int kLocoChunk = 128;

// Column view (k x N) of a row-major (N x k) pool array: the same memory, env-major.
template <typename RowArr>
Eigen::Map<const Eigen::MatrixXf> cols(const RowArr& a) {
  return Eigen::Map<const Eigen::MatrixXf>(a.data(), a.cols(), a.rows());
}

}  // namespace

LocoManipulationEnv::LocoManipulationEnv(const LocoManipulationSettings& s,
                                         engine::PhysicsPoolFactory physics)
    : s_(s),
      robot_(engine::load_robot(s.robot, s.actuators)),
      physics_(std::move(physics)),
      oracle_(s.oracle, s.num_envs),
      driver_(s.task, s.num_envs, robot_->num_joints(), s.max_episode_steps, kLocoChunk) {
  const int n = s.num_envs;
  num_joints_ = robot_->num_joints();
  const int j = num_joints_;
  spec_.num_envs = n;
  spec_.action_dim = j;
  spec_.max_episode_steps = s.max_episode_steps;
  spec_.control_dt = static_cast<float>(s.physics_dt * s.decimation);
  describe_tables(spec_, lm::kRewardTerms, lm::kObservationSegments, lm::kEpisodeMetrics, j);
  spec_.end_causes.assign(lm::kEndCauseNames.begin(), lm::kEndCauseNames.end());
  spec_.mode_names = oracle_.automaton().graph().names();
  // Trace: what plots and `ogmp play` recordings show (the full pose, for replay).
  spec_.trace_names = {"robot_x",  "robot_y",   "base_z",    "object_x",  "object_y", "target_x",
                       "target_y", "mode",      "base_qw",   "base_qx",   "base_qy",  "base_qz",
                       "object_z", "object_qw", "object_qx", "object_qy", "object_qz"};
  for (const auto& name : robot_->joint_names) spec_.trace_names.push_back("q/" + name);
  // Observation rows by name, in write_observations()'s order.
  spec_.obs_names = {"base_z", "base_qw", "base_qx", "base_qy", "base_qz"};
  for (const auto& name : robot_->joint_names) spec_.obs_names.push_back("q/" + name);
  for (const char* name : {"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"})
    spec_.obs_names.emplace_back(name);
  for (const auto& name : robot_->joint_names) spec_.obs_names.push_back("qdot/" + name);
  for (const char* name : {"object_minus_base_x", "object_minus_base_y", "target_minus_base_x",
                           "target_minus_base_y", "phase_sin", "phase_cos"}) {
    spec_.obs_names.emplace_back(name);
  }

  batch_.obs = Eigen::MatrixXf::Zero(spec_.obs_dim, n);
  batch_.reward = Eigen::VectorXf::Zero(n);
  batch_.reward_terms =
      Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(spec_.reward_terms.size()), n);
  batch_.terminated = rl::Mask::Zero(n);
  batch_.truncated = rl::Mask::Zero(n);
  batch_.mode_from = batch_.mode_to = Eigen::ArrayXi::Zero(n);
  batch_.episode_metrics =
      Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(spec_.episode_metrics.size()), n);
  batch_.trace = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(spec_.trace_names.size()), n);
  batch_.end_cause = Eigen::ArrayXi::Zero(n);
  rng_.resize(static_cast<size_t>(n));
  placements_.resize(static_cast<size_t>(n));
  targets_ = Eigen::MatrixXf::Zero(j, n);
  target_ = Eigen::MatrixXf::Zero(2, n);
  heading_ = Eigen::ArrayXf::Zero(n);
  robot_yaw_ = Eigen::ArrayXf::Zero(n);
  torque_prev_ = Eigen::MatrixXf::Zero(j, n);
  default_pos_ = robot_->default_joint_pos.cast<float>().array();
  contacts_in_manipulate_ = Eigen::ArrayXi::Zero(n);
  rho_violated_ = fell_ = handed_over_ = rl::Mask::Zero(n);
  rho_cause_ = Eigen::ArrayXi::Constant(n, -1);
}

LocoManipulationEnv::~LocoManipulationEnv() = default;

const engine::WorldPool& LocoManipulationEnv::bullet_pool() const {
  if (const auto* bullet = dynamic_cast<const engine::WorldPool*>(pool_.get())) return *bullet;
  throw Error(std::string("this env's worlds are stepped by ") +
              std::string(pool_ ? pool_->physics_name() : "no pool yet") +
              ", not Bullet: replays and recordings need the Bullet pool");
}

void LocoManipulationEnv::set_evaluation(bool on) {
  if (on != evaluation_) pool_.reset();  // the joint randomisation differs: rebuild on reset
  evaluation_ = on;
}

void LocoManipulationEnv::build_pool() {
  engine::SceneSpec scene = engine::make_scene(s_.robot, s_.object, s_.terrain);
  scene.robot = robot_;  // with the configured actuator profile
  scene.physics_dt = s_.physics_dt;
  scene.decimation = s_.decimation;
  scene.contact_solver = s_.contact_solver;
  scene.solver_iterations = s_.solver_iterations;
  scene.shared_solver = s_.shared_solver;
  scene.link_damping = s_.link_damping;
  const bool randomised_start =
      s_.single_mode == Rmd::kManipulate || s_.single_mode == Rmd::kDetach;
  scene.joint_offset_range = evaluation_        ? s_.eval_joint_offset
                             : randomised_start ? s_.single_mode_joint_offset
                                                : s_.train_joint_offset;
  pool_ = physics_ ? physics_(std::move(scene), s_.num_envs, seed_, s_.first_env)
                   : std::make_unique<engine::WorldPool>(std::move(scene), s_.num_envs, seed_,
                                                         s_.first_env);
  pool_->record_history();  // for exact resume (save_state)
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

void LocoManipulationEnv::begin_episodes(const rl::Mask& envs) {
  for (int e = 0; e < s_.num_envs; ++e) {
    if (!envs[e]) continue;
    Rng& r = rng_[static_cast<size_t>(e)];
    const float h = s_.heading_max > s_.heading_min
                        ? static_cast<float>(r.uniform(s_.heading_min, s_.heading_max))
                        : s_.heading_min;
    heading_[e] = h;
    const Eigen::Vector2f dir(std::cos(h), std::sin(h));
    target_.col(e) = s_.target_distance * dir;
    auto& p = placements_[static_cast<size_t>(e)];
    p.position << s_.object_start * dir.x(), s_.object_start * dir.y(), s_.object_spawn_height;
    p.yaw = h;
    p.base_velocity.setZero();
    if (s_.single_mode > Rmd::kReach) place_for_single_mode(e, r, h);
    driver_.episode_step[e] = 0;
    contacts_in_manipulate_[e] = 0;
    torque_prev_.col(e).setZero();
  }
  pool_->reset(envs.cast<bool>(), placements_);
  compute_robot_yaw();
  oracle_.begin(envs, feedback());
}

// The robot always starts at the origin facing +x (engine/world_pool.hpp), so its floating base
// is randomised relative to the task instead: the heading turns by U(-yaw, yaw) and object and
// target shift by U(-a, a) per axis. Manipulate: the object within the reach threshold ahead,
// the target as far beyond it as in the whole task, and the base already moving toward the
// target (the reference moves at its speed from the first step; a start at rest falls behind the
// rho bound within 0.5 s). Detach: the robot on the target (soccer) or the box on it, the object
// within reach, the base at rest or arriving along the heading (single_mode_detach_base_speed).
void LocoManipulationEnv::place_for_single_mode(int e, Rng& r, float heading) {
  const float yaw =
      static_cast<float>(r.uniform(-s_.single_mode_yaw_offset, s_.single_mode_yaw_offset));
  const float dx = static_cast<float>(
      r.uniform(-s_.single_mode_position_offset, s_.single_mode_position_offset));
  const float dy = static_cast<float>(
      r.uniform(-s_.single_mode_position_offset, s_.single_mode_position_offset));
  const float h = heading + yaw;
  heading_[e] = h;
  const Eigen::Vector2f dir(std::cos(h), std::sin(h)), shift(dx, dy);
  const Eigen::Vector2f object = 0.75f * s_.oracle.reach_threshold * dir + shift;
  auto& p = placements_[static_cast<size_t>(e)];
  p.position.head<2>() = object;
  p.yaw = h;
  if (s_.single_mode == Rmd::kManipulate) {
    target_.col(e) = object + (s_.target_distance - s_.object_start) * dir;
    const Eigen::Vector2f to_target = target_.col(e).normalized();
    p.base_velocity << start_speed(s_.single_mode_base_speed, r) * to_target, 0.0f;
    return;
  }
  if (s_.oracle.variant == oracle::DetachVariant::kBox) {
    target_.col(e) = object;
  } else {
    target_.col(e) = shift;
  }
  p.base_velocity << start_speed(s_.single_mode_detach_base_speed, r) * dir, 0.0f;
}

// U(lo, hi) times the reference speed; no draw where the range is one value (so a start at rest
// leaves the episode stream as it was before moving starts existed).
float LocoManipulationEnv::start_speed(const Eigen::Vector2f& lo_hi, Rng& r) const {
  const float fraction =
      lo_hi[1] > lo_hi[0] ? static_cast<float>(r.uniform(lo_hi[0], lo_hi[1])) : lo_hi[0];
  return fraction * s_.oracle.speed;
}

// A single mode's episode ends when the oracle leaves the mode. A handoff is cut off like a
// time-out (its value bootstrapped), not failed; a drop to a lower rank is a termination.
void LocoManipulationEnv::end_on_transition(rl::StepBatch& batch, rl::Mask& done) {
  if (s_.single_mode < 0) return;
  for (int e = 0; e < s_.num_envs; ++e) {
    handed_over_[e] = 0;
    if (done[e]) continue;
    const SingleModeEnd end =
        single_mode_end(s_.single_mode, s_.oracle.ranks, batch.mode_from[e], batch.mode_to[e]);
    if (end == SingleModeEnd::kStays) continue;
    handed_over_[e] = end == SingleModeEnd::kHandoff;
    (end == SingleModeEnd::kHandoff ? batch.truncated : batch.terminated)[e] = 1;
    done[e] = 1;
  }
}

void LocoManipulationEnv::reset(uint64_t seed) {
  if (!pool_ || seed != seed_) {
    seed_ = seed;
    build_pool();
  }
  seed_reset_streams(seed, rng_, s_.first_env);
  begin_episodes(rl::Mask::Ones(s_.num_envs));
  if (s_.random_initial_episode_length && !evaluation_) {
    spread_first_timeouts(rng_, driver_.episode_step, s_.max_episode_steps);
  }
  clear_step_outcome(batch_, oracle_.automaton().mode());
  write_observations();
}

void LocoManipulationEnv::simulate(const Eigen::MatrixXf& actions) {
  // Joint targets; the pool clamps them to the robot's action clamp.
  ++steps_;
  targets_ = actions * s_.action_scale;
  if (s_.action_offset_default) targets_.colwise() += default_pos_.matrix();
  pool_->step(targets_.data());
}

bool LocoManipulationEnv::kernel(int e, Eigen::MatrixXf::ConstColXpr ref, int mode,
                                 float preference) {
  const engine::PoolState& st = pool_->state();
  const bool manipulating = mode == Rmd::kManipulate, detaching = mode >= Rmd::kDetach;
  const Eigen::Vector3f p = st.base_pos.row(e).transpose();
  const Eigen::Vector3f obj = st.object_pos.row(e).transpose();
  Eigen::Vector4f q_ref = ref.segment<4>(Rmd::kBaseQuat);
  if (s_.free_yaw_in_detach && detaching) {
    q_ref << std::cos(0.5f * robot_yaw_[e]), 0.0f, 0.0f, std::sin(0.5f * robot_yaw_[e]);
  }
  const lm::StepInputs in{p,
                          st.base_lin_vel.row(e).transpose(),
                          st.base_ang_vel.row(e).transpose(),
                          st.base_quat.row(e).transpose(),
                          q_ref,
                          obj,
                          st.object_lin_vel.row(e).transpose(),
                          ref,
                          st.joint_torque.row(e).transpose(),
                          st.joint_vel.row(e).transpose(),
                          st.joint_pos.row(e).transpose(),
                          torque_prev_.col(e).array(),
                          default_pos_,
                          static_cast<float>(robot_->tau_max),
                          static_cast<float>(robot_->qdot_max),
                          s_.proximity_radius,
                          preference,
                          manipulating,
                          detaching};
  auto t = batch_.reward_terms.col(e);
  write_reward_terms<lm::kRewardTerms>(s_.weights, in, t);
  batch_.reward[e] = t.sum();
  torque_prev_.col(e) = in.torque.matrix();

  // Terminations: the rho bounds (paper eq. 2) in training only (unless an evaluation keeps them,
  // eval.rho_terminations), the object's in detach only, the base's in detach its own if set.
  int rho_cause = -1;
  if (!evaluation_ || s_.eval_rho_terminations) {
    const Eigen::Vector3f& base_bound = detaching ? s_.base_rho_detach : s_.base_rho;
    const int axis = oracle::first_rho_violation(p, ref.segment<3>(Rmd::kBasePos), base_bound);
    if (axis >= 0) {
      rho_cause = lm::rho_end_cause(axis, p[axis] > ref[Rmd::kBasePos + axis]);
    } else if (detaching) {
      const int object_axis = oracle::first_rho_violation(
          obj.head<2>(), ref.segment<2>(Rmd::kObjectPos), s_.object_rho);
      if (object_axis >= 0) {
        rho_cause = lm::rho_end_cause(3 + object_axis,
                                      obj[object_axis] > ref[Rmd::kObjectPos + object_axis]);
      }
    }
  }
  const bool outside = rho_cause >= 0;
  rho_cause_[e] = rho_cause;
  const bool fell = p.z() < s_.fall_height;
  const bool unstable = st.engine_reset[e] != 0;
  if (manipulating) contacts_in_manipulate_[e] += st.contact_onsets[e];
  rho_violated_[e] = outside;
  fell_[e] = fell;

  auto tr = batch_.trace.col(e);
  tr.head<17>() << p.x(), p.y(), p.z(), obj.x(), obj.y(), target_(0, e), target_(1, e),
      static_cast<float>(mode), in.base_quat[0], in.base_quat[1], in.base_quat[2], in.base_quat[3],
      obj.z(), st.object_quat(e, 0), st.object_quat(e, 1), st.object_quat(e, 2),
      st.object_quat(e, 3);
  tr.tail(num_joints_) = in.joint_pos.matrix();
  return outside || fell || unstable;
}

void LocoManipulationEnv::end_episode(int e, Eigen::MatrixXf::ColXpr metrics) const {
  const engine::PoolState& st = pool_->state();
  const Eigen::Vector2f robot = st.base_pos.row(e).head<2>().transpose();
  const Eigen::Vector2f obj = st.object_pos.row(e).head<2>().transpose();
  const Eigen::Vector2f target = target_.col(e);
  const Eigen::Vector2f dir(std::cos(heading_[e]), std::sin(heading_[e]));
  const lm::EpisodeInputs in{
      batch_.truncated[e] != 0,
      // A reach or manipulate policy of the multi-policy baseline succeeds by handing over.
      s_.single_mode == Rmd::kReach || s_.single_mode == Rmd::kManipulate
          ? handed_over_[e] != 0
          : episode_success(s_.oracle.variant, s_.success, robot, obj,
                            st.object_lin_vel.row(e).matrix().norm(), target, dir),
      fell_[e] != 0, rho_violated_[e] != 0, st.engine_reset[e] != 0,
      oracle_.automaton().max_rank()[e] >= s_.oracle.ranks[Rmd::kDetach],
      contacts_in_manipulate_[e]};
  write_episode_metrics<lm::kEpisodeMetrics>(in, metrics);
}

int LocoManipulationEnv::end_cause(int e, const rl::StepBatch& batch) const {
  if (pool_->state().engine_reset[e] != 0) return lm::kEndUnstable;
  if (fell_[e] != 0) return lm::kEndFall;
  if (rho_cause_[e] >= 0) return rho_cause_[e];
  if (handed_over_[e] != 0) return lm::kEndHandedOver;
  if (batch.terminated[e] != 0) return lm::kEndLeftMode;
  return lm::kEndTimeLimit;
}

void LocoManipulationEnv::write_observations() {
  const lm::ObservationInputs in{pool_->state(), target_, oracle_.automaton().phase(),
                                 s_.oracle.horizon_steps};
  for_each_env(s_.num_envs, kLocoChunk, [&](int e) {
    write_observation<lm::kObservationSegments>(in, e, spec_.observation_segments,
                                                batch_.obs.col(e));
  });
}

// The task's own per-env state, then the world pool's (which replays each world on load).
// Checkpoints of builds before exact resume hold only the first three values (kLegacyBytes).
namespace {
constexpr uint64_t kStateMagic = 0x32564E454D4C504FULL;  // "OPLMENV2", little-endian
constexpr size_t kLegacyBytes = 2 * sizeof(uint64_t) + 1;

// What every saved form starts with (after the magic in the current one): the episode seed, the
// steps taken and whether the envs were evaluating.
struct StateHeader {
  uint64_t seed = 0, steps = 0;
  uint8_t evaluation = 0;
};

StateHeader read_header(ByteReader& r) {
  StateHeader h;
  r.value(h.seed).value(h.steps).value(h.evaluation);
  return h;
}
constexpr uint64_t kRankStatesMagic = 0x31534B4E524D4C50ULL;  // "PLMRNKS1": ranks' shares
}  // namespace

template <typename Io, typename Env>
void LocoManipulationEnv::serialise(Io& io, Env& env) {
  auto& a = env.oracle_.automaton();
  io.array(env.target_)
      .array(env.heading_)
      .array(env.robot_yaw_)
      .array(env.targets_)
      .array(env.torque_prev_)
      .array(env.contacts_in_manipulate_)
      .array(env.rho_violated_)
      .array(env.fell_)
      .array(env.handed_over_)
      .array(env.driver_.episode_step)
      .array(env.driver_.done)
      .array(env.driver_.preference);
  if constexpr (std::is_const_v<Env>) {
    io.array(a.mode()).array(a.phase()).array(a.max_rank()).array(env.oracle_.window().data());
  } else {
    io.array(a.mutable_mode())
        .array(a.mutable_phase())
        .array(a.mutable_max_rank())
        .array(env.oracle_.mutable_window().data());
  }
  auto& b = env.batch_;
  io.array(b.obs)
      .array(b.reward)
      .array(b.reward_terms)
      .array(b.terminated)
      .array(b.truncated)
      .array(b.mode_from)
      .array(b.mode_to)
      .array(b.mode)
      .array(b.episode_metrics)
      .array(b.trace);
}

std::string LocoManipulationEnv::save_state() const {
  ByteWriter w;
  w.value(kStateMagic).value(seed_).value(steps_).value(static_cast<uint8_t>(evaluation_));
  Eigen::MatrixXf placements(4, s_.num_envs);
  for (size_t e = 0; e < rng_.size(); ++e) {
    placements.col(static_cast<Eigen::Index>(e)) << placements_[e].position, placements_[e].yaw;
  }
  w.array(pack_rngs(rng_)).array(placements);
  serialise(w, *this);
  w.bytes(pool_->save_state());
  return std::move(w).str();
}

std::string LocoManipulationEnv::load_state(std::string_view bytes) {
  const std::string what = s_.task + " env state";
  if (bytes.size() == kLegacyBytes) {
    ByteReader r(bytes, what);
    const StateHeader h = read_header(r);
    restart_episodes(h.seed, h.steps, h.evaluation != 0);
    return "the checkpoint holds no Bullet world state of these envs (an older build wrote it, "
           "or another number of ranks): the " +
           std::to_string(s_.num_envs) +
           " envs start new episodes, so this run no longer follows the uninterrupted one "
           "exactly";
  }
  ByteReader r(bytes, what);
  uint64_t magic = 0;
  r.value(magic);
  if (magic != kStateMagic) throw Error(what + ": not a saved " + s_.task + " env");
  const StateHeader h = read_header(r);
  const uint64_t seed = h.seed, steps = h.steps;
  const uint8_t eval = h.evaluation;
  RngStates rng(2 * static_cast<Eigen::Index>(rng_.size()));
  Eigen::MatrixXf placements(4, s_.num_envs);
  r.array(rng).array(placements);
  serialise(r, *this);
  std::string_view pool_bytes;
  r.bytes(pool_bytes);
  if (!r.done()) throw Error(what + ": unexpected trailing bytes");
  unpack_rngs(rng, rng_);
  for (size_t e = 0; e < rng_.size(); ++e) {
    const auto col = placements.col(static_cast<Eigen::Index>(e));
    placements_[e].position = col.head<3>();
    placements_[e].yaw = col[3];
  }
  steps_ = steps;
  if (!pool_ || seed != seed_ || (eval != 0) != evaluation_) {
    seed_ = seed;
    evaluation_ = eval != 0;
    build_pool();
  }
  try {
    pool_->load_state(pool_bytes);
  } catch (const Error& e) {
    restart_episodes(seed, steps, eval != 0);
    return std::string(e.what()) + ": the " + std::to_string(s_.num_envs) +
           " envs start new episodes, so this run no longer follows the uninterrupted one exactly";
  }
  return {};
}

// Data-parallel runs: the whole run's state holds each rank's share as it saved it (the worlds
// cannot be cut apart without replaying them). Sliced for the same shares it gives each rank
// its own part back, so a resume on the same number of ranks is exact; for other shares it
// gives the header alone, the legacy form, so the envs start new episodes with the warning.
std::string LocoManipulationEnv::merge_states(const std::vector<std::string>& parts,
                                              const std::vector<int>& envs) const {
  if (parts.size() == 1) return parts.front();
  ByteWriter w;
  w.value(kRankStatesMagic).value(static_cast<uint64_t>(parts.size()));
  for (size_t k = 0; k < parts.size(); ++k) w.value(static_cast<uint64_t>(envs[k])).bytes(parts[k]);
  return std::move(w).str();
}

std::string LocoManipulationEnv::slice_state(std::string_view whole, int total, int first,
                                             int count) const {
  const std::string what = s_.task + " env state";
  if (whole.size() == kLegacyBytes) return std::string(whole);
  ByteReader r(whole, what);
  uint64_t magic = 0;
  r.value(magic);
  std::string_view header_of = whole;  // a state whose header (seed, steps, evaluation) counts
  if (magic == kRankStatesMagic) {
    uint64_t parts = 0;
    r.value(parts);
    uint64_t offset = 0;
    for (uint64_t k = 0; k < parts; ++k) {
      uint64_t envs = 0;
      std::string_view part;
      r.value(envs).bytes(part);
      if (k == 0) header_of = part;
      if (offset == static_cast<uint64_t>(first) && envs == static_cast<uint64_t>(count))
        return std::string(part);
      offset += envs;
    }
  } else if (first == 0 && count == total) {
    return std::string(whole);
  }
  ByteReader h(header_of, what);
  uint64_t inner = 0;
  h.value(inner);
  if (inner != kStateMagic) throw Error(what + ": not a saved " + s_.task + " env");
  const StateHeader header = read_header(h);
  ByteWriter w;
  w.value(header.seed).value(header.steps).value(header.evaluation);
  return std::move(w).str();
}

// Fresh episodes from a seed derived from the saved one and the steps taken, so a resumed run
// does not replay the episodes it already saw. (Steps, not resets: every rank of a
// data-parallel run counts the same steps.)
void LocoManipulationEnv::restart_episodes(uint64_t seed, uint64_t steps, bool evaluation) {
  evaluation_ = evaluation;
  reset(splitmix64(seed ^ (steps * 0x9e3779b97f4a7c15ULL)));
  steps_ = steps;
}

}  // namespace ogmp::tasks
