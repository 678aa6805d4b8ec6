#pragma once
// N independent Bullet worlds (robot + object + terrain each) stepped together with
// tbb::parallel_for over chunks of envs. The hot path allocates nothing and takes no locks:
// env i only touches its own world, its own RNG stream and row i of every state array, so the
// result is the same bit for bit whatever the thread count.
//
//   SceneSpec scene = make_scene("unitree_h1", "soccer_ball");
//   scene.physics_dt = 1.0 / 120.0, scene.decimation = 4;  // a task's [env] clock
//   WorldPool pool(scene, 4096, /*seed=*/42);
//   pool.step(targets);                        // (N x J) absolute joint targets
//   const PoolState& s = pool.state();         // SoA views, see pool_state.hpp
//   pool.reset(done, placements);              // masked reset with object placement
#include <tbb/partitioner.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/rng.hpp"
#include "engine/joint_chatter.hpp"
#include "engine/physics_pool.hpp"
#include "engine/pool_state.hpp"
#include "engine/scene.hpp"

namespace ogmp::engine {

class EnvWorld;
class SceneShapes;

class WorldPool final : public PhysicsPool {
 public:
  // Builds num_envs worlds (in parallel) and resets them all. Env i draws its reset
  // randomisation from Rng::stream(seed, StreamFamily::kEngine, first_env + i) (first_env: the
  // global index of env 0 where ranks share a run).
  WorldPool(SceneSpec scene, int num_envs, uint64_t seed, int first_env = 0);
  ~WorldPool() override;
  WorldPool(const WorldPool&) = delete;
  WorldPool& operator=(const WorldPool&) = delete;

  // Advances every env by one control step: `decimation` substeps of explicit PD towards the
  // targets, each clamped to ±RobotModel::action_clamp. joint_targets is (N x J) row-major, or
  // N*J floats env-major (the memory of a column-major J x N matrix).
  //
  // Non-finite targets are refused: ogmp::Error names the first bad env and joint, and no env
  // is stepped (a NaN action is a learner bug; clamping it would hide it). A world whose state
  // turns non-finite or leaves SceneSpec's bounds is reset to its last placement, flagged in
  // state().engine_reset and counted in counters().unstable_resets; the others are unaffected.
  void step(const RowArrayXXf& joint_targets);
  void step(const float* joint_targets) override;

  // Resets the envs where mask is true: base at (0, 0, spawn_height) facing +x, joints at the
  // default pose plus U(-r, r) (r = SceneSpec::joint_offset_range, clamped to the limits) at
  // rest, the base moving at the placement's base_velocity (default zero), the object at rest at
  // its placement (default: ObjectSpec::default_position, yaw 0). placements has N entries;
  // those of unmasked envs are ignored.
  void reset(const EnvMask& mask);
  void reset(const EnvMask& mask, std::span<const ResetPlacement> placements) override;
  void reset_all();

  const PoolState& state() const override { return state_; }
  const PoolCounters& counters() const override { return counters_; }
  const SceneSpec& scene() const override { return scene_; }
  const RobotModel& robot() const { return *scene_.robot; }
  int num_envs() const override { return num_envs_; }
  std::string_view physics_name() const override { return "bullet"; }
  // The world pose of every robot body of env i (UrdfModel::bodies order, each body's top-link
  // frame) as the last step or reset left it; `out` is resized to the body count. Read-only:
  // for recordings and replays, off the hot path.
  void body_poses(int i, std::vector<FramePose>& out) const;
  // The collision shapes every world shares (the terrain pieces, for replays).
  const SceneShapes& shapes() const { return *shapes_; }
  int num_joints() const { return num_joints_; }
  int num_feet() const { return static_cast<int>(scene_.robot->foot_bodies.size()); }
  double env_dt() const { return scene_.physics_dt * scene_.decimation; }

  // Exact resume. A world's state cannot be read out of Bullet whole (contact manifolds, their
  // warm-start impulses, the pair order), but a world is deterministic given its history since
  // a reset: so while recording, each env keeps the reset that began its current stretch (joint
  // positions, object placement, and what Bullet carries through a teleport: the overlapping
  // pairs and the object's world inertia, EnvWorld) and every joint target applied since.
  // save_state() writes that plus the reset streams, counters and state arrays; load_state()
  // rebuilds each world by replaying its stretch (in parallel) and checks that the replay lands on
  // the saved state arrays bit for bit. A stretch ends at every reset, so a task that resets its
  // episodes keeps at most an episode's targets per env. Each env's log keeps its capacity across
  // resets, so after the longest stretch a recording pool allocates nothing more. Recording is off
  // until record_history() turns it on, before the first step (a benchmark that never resets would
  // grow its logs without bound).
  void record_history() override;
  bool recording_history() const { return recording_; }
  // Throws ogmp::Error unless recording.
  std::string save_state() const override;
  // Throws ogmp::Error naming what differs when the bytes are not a pool of this scene's shape
  // or when a replay does not reproduce the saved state (another build's arithmetic); the
  // pool's state is then unspecified (reset it). Turns recording on.
  void load_state(std::string_view bytes) override;

  // The Bullet world of env i, for benchmarks (a bare stepping loop) and tests (fault
  // injection). Tasks should not need it.
  EnvWorld& env_world(int i) { return *worlds_[i]; }
  const EnvWorld& env_world(int i) const { return *worlds_[i]; }

 private:
  void step_env(int i, const float* targets);
  void advance_env(int i, const float* clamped_targets);
  void reset_env(int i, const ResetPlacement& placement);
  // Joint positions q (J) at rest, the base at the placement's velocity, the object at
  // `placement`; the state rows of a reset.
  void teleport(int i, const double* q, const ResetPlacement& placement);
  void replay_stretch(int i);
  void write_state(int i);
  bool is_sane(int i) const;

  SceneSpec scene_;
  int num_envs_;
  int num_joints_;
  std::unique_ptr<SceneShapes> shapes_;
  std::vector<std::unique_ptr<EnvWorld>> worlds_;
  std::vector<Rng> rngs_;                   // one reset stream per env
  std::vector<ResetPlacement> placements_;  // the last placement per env
  PoolState state_;
  RowArrayXXf clamped_targets_;  // (N x J), scratch for step
  Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> reset_q_;  // (N x J)
  Eigen::Array<uint64_t, Eigen::Dynamic, 1> unstable_count_;                       // per env (N)
  std::vector<ChatterTrace> chatter_;  // per env and joint (N x J): the chatter measure's past
  PoolCounters counters_;
  // Per env, while recording: the stretch since its last reset (see record_history).
  struct Stretch {
    std::vector<double> reset_q;  // joint positions set at the reset (J)
    ResetPlacement placement;
    std::vector<int32_t> pairs;  // EnvWorld::overlapping_pairs right after the teleport
    double inertia_basis[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // EnvWorld::object_inertia_basis
    std::vector<float> targets;  // clamped joint targets of every step since (J per step)
  };
  bool recording_ = false;
  std::vector<Stretch> stretches_;
  tbb::affinity_partitioner partitioner_;  // keeps env i on the same core across steps
};

}  // namespace ogmp::engine
