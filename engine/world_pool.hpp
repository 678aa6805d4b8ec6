#pragma once
// N independent Bullet worlds (robot + object + terrain each) stepped together with
// tbb::parallel_for over chunks of envs. The hot path allocates nothing and takes no locks:
// env i only touches its own world, its own RNG stream and row i of every state array, so the
// result is the same bit for bit whatever the thread count.
//
//   WorldPool pool(make_scene("unitree_h1", "soccer_ball"), 4096, /*seed=*/42);
//   pool.step(targets);                        // (N x J) absolute joint targets
//   const PoolState& s = pool.state();         // SoA views, see pool_state.hpp
//   pool.reset(done, placements);              // masked reset with object placement
#include <tbb/partitioner.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/rng.hpp"
#include "engine/pool_state.hpp"
#include "engine/scene.hpp"

namespace ogmp::engine {

class EnvWorld;
class SceneShapes;

using EnvMask = Eigen::Array<bool, Eigen::Dynamic, 1>;  // (N)

// Where reset puts an env's object: position of its link origin in the env's world frame and a
// yaw about z. The robot always starts at the origin, facing +x, at its default pose
// (as the reference implementation: docs/reference-settings.md).
struct ObjectPlacement {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  float yaw = 0;

  // `distance` from the env origin along `heading` (rad from +x), its link origin `height`
  // above the ground (a ball's radius, a box's half size), yawed to face along the heading.
  static ObjectPlacement along(double distance, double heading, double height) {
    return {Eigen::Vector3f(float(distance * std::cos(heading)),
                            float(distance * std::sin(heading)), float(height)),
            float(heading)};
  }
};

// A frame in an env's world frame: position and quaternion (w, x, y, z), as PoolState stores them.
struct FramePose {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Vector4f quat = Eigen::Vector4f(1, 0, 0, 0);
};

class WorldPool {
 public:
  // Builds num_envs worlds (in parallel) and resets them all. Env i draws its reset
  // randomisation from Rng::stream(seed, StreamFamily::kEngine, first_env + i) (first_env: the
  // global index of env 0 where ranks share a run).
  WorldPool(SceneSpec scene, int num_envs, uint64_t seed, int first_env = 0);
  ~WorldPool();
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
  void step(const float* joint_targets);

  // Resets the envs where mask is true: base at (0, 0, spawn_height) facing +x, joints at the
  // default pose plus U(-r, r) (r = SceneSpec::joint_offset_range, clamped to the limits), all
  // velocities zero, the object at its placement (default: ObjectSpec::default_position, yaw
  // 0). placements has N entries; those of unmasked envs are ignored.
  void reset(const EnvMask& mask);
  void reset(const EnvMask& mask, std::span<const ObjectPlacement> placements);
  void reset_all();

  const PoolState& state() const { return state_; }
  const PoolCounters& counters() const { return counters_; }
  const SceneSpec& scene() const { return scene_; }
  const RobotModel& robot() const { return *scene_.robot; }
  int num_envs() const { return num_envs_; }
  // The world pose of every robot body of env i (UrdfModel::bodies order, each body's top-link
  // frame) as the last step or reset left it; `out` is resized to the body count. Read-only:
  // for recordings and replays, off the hot path.
  void body_poses(int i, std::vector<FramePose>& out) const;
  // The collision shapes every world shares (the terrain pieces, for replays).
  const SceneShapes& shapes() const { return *shapes_; }
  int num_joints() const { return num_joints_; }
  int num_feet() const { return static_cast<int>(scene_.robot->foot_bodies.size()); }
  double env_dt() const { return scene_.physics_dt * scene_.decimation; }

  // The Bullet world of env i, for benchmarks (a bare stepping loop) and tests (fault
  // injection). Tasks should not need it.
  EnvWorld& env_world(int i) { return *worlds_[i]; }

 private:
  void step_env(int i, const float* targets);
  void reset_env(int i, const ObjectPlacement& placement);
  void write_state(int i);
  bool is_sane(int i) const;

  SceneSpec scene_;
  int num_envs_;
  int num_joints_;
  std::unique_ptr<SceneShapes> shapes_;
  std::vector<std::unique_ptr<EnvWorld>> worlds_;
  std::vector<Rng> rngs_;                    // one reset stream per env
  std::vector<ObjectPlacement> placements_;  // the last placement per env
  PoolState state_;
  RowArrayXXf clamped_targets_;  // (N x J), scratch for step
  Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> reset_q_;  // (N x J)
  Eigen::Array<uint64_t, Eigen::Dynamic, 1> unstable_count_;                       // per env (N)
  PoolCounters counters_;
  tbb::affinity_partitioner partitioner_;  // keeps env i on the same core across steps
};

}  // namespace ogmp::engine
