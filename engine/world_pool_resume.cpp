// WorldPool's exact resume: each env's stretch since its last reset is saved and replayed
// (engine/world_pool.hpp, record_history).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstring>
#include <sstream>

#include "common/bytes.hpp"
#include "common/error.hpp"
#include "common/rng_states.hpp"
#include "engine/bullet_world.hpp"
#include "engine/world_pool.hpp"

namespace ogmp::engine {
namespace {

// "GMPPOOL2", little-endian: each stretch holds the base velocity of its reset. A pool whose
// every stretch started at rest writes "GMPPOOL1", the format of before resets could start the
// base moving (no velocities), so those states stay byte for byte what earlier builds wrote.
constexpr uint64_t kMagicMoving = 0x324C4F4F50504D47ULL;
constexpr uint64_t kMagicAtRest = 0x314C4F4F50504D47ULL;

// Every state array, in one fixed order: f(name, the array of each state passed).
template <typename F, typename... State>
void for_each_array(F&& f, State&... s) {
  f("base_pos", s.base_pos...);
  f("base_quat", s.base_quat...);
  f("base_lin_vel", s.base_lin_vel...);
  f("base_ang_vel", s.base_ang_vel...);
  f("base_lin_vel_local", s.base_lin_vel_local...);
  f("base_ang_vel_local", s.base_ang_vel_local...);
  f("projected_gravity", s.projected_gravity...);
  f("joint_pos", s.joint_pos...);
  f("joint_vel", s.joint_vel...);
  f("joint_torque", s.joint_torque...);
  f("object_pos", s.object_pos...);
  f("object_quat", s.object_quat...);
  f("object_lin_vel", s.object_lin_vel...);
  f("object_ang_vel", s.object_ang_vel...);
  f("foot_contact", s.foot_contact...);
  f("object_contact", s.object_contact...);
  f("contact_onsets", s.contact_onsets...);
  f("engine_reset", s.engine_reset...);
}

// The first env whose row of a differs from b's, -1 if none.
template <typename A>
Eigen::Index first_differing_row(const A& a, const A& b) {
  for (Eigen::Index row = 0; row < a.rows(); ++row) {
    for (Eigen::Index col = 0; col < a.cols(); ++col) {
      const auto x = a(row, col), y = b(row, col);
      if (std::memcmp(&x, &y, sizeof(x)) != 0) return row;
    }
  }
  return -1;
}

}  // namespace

void WorldPool::record_history() {
  if (recording_) return;
  if (counters_.steps != 0)
    throw Error("WorldPool::record_history: recording must start before the first step");
  recording_ = true;
  stretches_.assign(size_t(num_envs_), Stretch{});
  for (int i = 0; i < num_envs_; ++i) {
    Stretch& s = stretches_[size_t(i)];
    // The stretch starts at the construction's reset.
    s.reset_q.assign(reset_q_.row(i).data(), reset_q_.row(i).data() + num_joints_);
    s.placement = placements_[size_t(i)];
    worlds_[size_t(i)]->overlapping_pairs(s.pairs);
    worlds_[size_t(i)]->object_inertia_basis(s.inertia_basis);
  }
}

std::string WorldPool::save_state() const {
  if (!recording_) throw Error("WorldPool::save_state: the pool does not record its history");
  bool moving = false;
  for (const Stretch& s : stretches_) moving = moving || !s.placement.base_velocity.isZero(0);
  ByteWriter w;
  w.value(moving ? kMagicMoving : kMagicAtRest)
      .value(int32_t(num_envs_))
      .value(int32_t(num_joints_));
  w.array(pack_rngs(rngs_)).array(unstable_count_);
  w.value(counters_.steps)
      .value(counters_.env_steps)
      .value(counters_.substeps)
      .value(counters_.resets)
      .value(counters_.unstable_resets);
  for_each_array([&](const char*, const auto& a) { w.array(a); }, state_);
  for (const Stretch& s : stretches_) {
    w.value(s.placement.position.x())
        .value(s.placement.position.y())
        .value(s.placement.position.z())
        .value(s.placement.yaw);
    if (moving) {
      for (int k = 0; k < 3; ++k) w.value(s.placement.base_velocity[k]);
    }
    for (double b : s.inertia_basis) w.value(b);
    w.vector(s.reset_q).vector(s.pairs).vector(s.targets);
  }
  return std::move(w).str();
}

void WorldPool::load_state(std::string_view bytes) {
  ByteReader r(bytes, "world pool state");
  uint64_t magic = 0;
  int32_t envs = 0, joints = 0;
  r.value(magic).value(envs).value(joints);
  if (magic != kMagicMoving && magic != kMagicAtRest)
    throw Error("world pool state: not a saved world pool");
  if (envs != num_envs_ || joints != num_joints_) {
    throw Error("world pool state: saved for " + std::to_string(envs) + " envs x " +
                std::to_string(joints) + " joints, this pool has " + std::to_string(num_envs_) +
                " x " + std::to_string(num_joints_));
  }
  RngStates rng(2 * num_envs_);
  r.array(rng).array(unstable_count_);
  r.value(counters_.steps)
      .value(counters_.env_steps)
      .value(counters_.substeps)
      .value(counters_.resets)
      .value(counters_.unstable_resets);
  PoolState saved = state_;  // the right shapes
  for_each_array([&](const char*, auto& a) { r.array(a); }, saved);
  stretches_.resize(size_t(num_envs_));
  const int max_pairs =
      2 * worlds_[0]->num_collision_objects() * worlds_[0]->num_collision_objects();
  for (Stretch& s : stretches_) {
    r.value(s.placement.position.x())
        .value(s.placement.position.y())
        .value(s.placement.position.z())
        .value(s.placement.yaw);
    s.placement.base_velocity.setZero();
    if (magic == kMagicMoving) {
      for (int k = 0; k < 3; ++k) r.value(s.placement.base_velocity[k]);
    }
    for (double& b : s.inertia_basis) r.value(b);
    r.vector(s.reset_q, uint64_t(num_joints_)).vector(s.pairs, uint64_t(max_pairs));
    r.vector(s.targets, bytes.size());
    if (s.reset_q.size() != size_t(num_joints_) || s.targets.size() % size_t(num_joints_) != 0) {
      throw Error("world pool state: a stretch of the wrong shape");
    }
  }
  if (!r.done()) throw Error("world pool state: unexpected trailing bytes");
  unpack_rngs(rng, rngs_);
  recording_ = true;

  // Replays run env by env in parallel: each touches only its own world and rows.
  std::vector<std::string> failures(static_cast<size_t>(num_envs_));
  tbb::parallel_for(tbb::blocked_range<int>(0, num_envs_, 1),
                    [&](const tbb::blocked_range<int>& b) {
                      for (int i = b.begin(); i != b.end(); ++i) {
                        try {
                          replay_stretch(i);
                        } catch (const Error& e) {
                          failures[size_t(i)] = e.what();
                        }
                      }
                    });
  for (int i = 0; i < num_envs_; ++i) {
    if (!failures[size_t(i)].empty())
      throw Error("world pool state: env " + std::to_string(i) + ": " + failures[size_t(i)]);
  }
  // An engine reset in the last step left the env at its reset with the flag up.
  state_.engine_reset = saved.engine_reset;
  std::string differs;
  for_each_array(
      [&](const char* name, const auto& replayed, const auto& stored) {
        if (!differs.empty()) return;
        const Eigen::Index env = first_differing_row(replayed, stored);
        if (env >= 0) differs = std::string(name) + " of env " + std::to_string(env);
      },
      state_, saved);
  if (!differs.empty()) {
    throw Error(
        "world pool state: replaying the saved joint targets does not reproduce the "
        "saved " +
        differs + " (a build with other floating-point arithmetic wrote it)");
  }
}

// Env i from its last reset through every recorded step, as step() and reset() took it there.
void WorldPool::replay_stretch(int i) {
  Stretch& s = stretches_[size_t(i)];
  worlds_[size_t(i)]->restore_object_inertia_basis(s.inertia_basis);
  teleport(i, s.reset_q.data(), s.placement);
  worlds_[size_t(i)]->restore_overlapping_pairs(s.pairs);
  const size_t steps = s.targets.size() / size_t(num_joints_);
  for (size_t k = 0; k < steps; ++k) {
    advance_env(i, s.targets.data() + k * size_t(num_joints_));
    if (!is_sane(i)) throw Error("the replay left the scene's bounds at step " + std::to_string(k));
  }
}

}  // namespace ogmp::engine
