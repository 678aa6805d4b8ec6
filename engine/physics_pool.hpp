#pragma once
// What a task needs of a physics engine: N envs of one scene, stepped together under the
// engine's PD (engine/pd_actuator.hpp) at the scene's dt and decimation, reset with an object
// placement, and read through PoolState (pool_state.hpp: the same frames, units and contact
// counting whatever steps the worlds). WorldPool (Bullet) trains and evaluates; other engines
// (engine_mujoco/) evaluate the same policies in another simulator.
//
// One virtual call per batch, never per env: the loops over envs live inside each pool.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "engine/pool_state.hpp"
#include "engine/scene.hpp"

namespace ogmp::engine {

using EnvMask = Eigen::Array<bool, Eigen::Dynamic, 1>;  // (N)

// What reset sets of an env beyond the robot's pose: the object's link origin in the env's world
// frame and its yaw about z, and the floating base's initial linear velocity (world frame; zero:
// at rest). The robot always starts at the origin, facing +x, at its default pose (as the
// reference implementation: docs/reference-settings.md); a moving start translates the whole
// robot rigidly (joint velocities stay zero), as the multi-policy baseline's manipulate and
// detach episodes begin (docs/multi-policy.md).
struct ResetPlacement {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  float yaw = 0;
  Eigen::Vector3f base_velocity = Eigen::Vector3f::Zero();

  // `distance` from the env origin along `heading` (rad from +x), its link origin `height`
  // above the ground (a ball's radius, a box's half size), yawed to face along the heading.
  static ResetPlacement along(double distance, double heading, double height) {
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

class PhysicsPool {
 public:
  virtual ~PhysicsPool() = default;

  // One control step of every env: `decimation` substeps of PD towards the targets (N*J floats,
  // env-major), each clamped to ±RobotModel::action_clamp. Non-finite targets are refused
  // (ogmp::Error naming the env and joint) before any env is stepped.
  virtual void step(const float* joint_targets) = 0;
  // Resets the envs where mask is true: base at (0, 0, spawn_height) facing +x, joints at the
  // default pose plus U(-r, r) (r = SceneSpec::joint_offset_range, clamped to the limits, drawn
  // from env i's engine stream), joints at rest, the base moving at the placement's
  // base_velocity, the object at rest at its placement (N entries).
  virtual void reset(const EnvMask& mask, std::span<const ResetPlacement> placements) = 0;

  virtual const PoolState& state() const = 0;
  virtual const PoolCounters& counters() const = 0;
  virtual const SceneSpec& scene() const = 0;
  virtual int num_envs() const = 0;
  // "bullet", "mujoco": what steps the worlds (for messages and reports).
  virtual std::string_view physics_name() const = 0;

  // Exact resume (WorldPool::save_state). A pool that cannot checkpoint its worlds throws
  // ogmp::Error saying so from save_state and load_state; record_history is then a no-op.
  virtual void record_history() = 0;
  virtual std::string save_state() const = 0;
  virtual void load_state(std::string_view bytes) = 0;

  const RobotModel& robot() const { return *scene().robot; }
  int num_joints() const { return robot().num_joints(); }
  int num_feet() const { return static_cast<int>(robot().foot_bodies.size()); }
  double env_dt() const { return scene().physics_dt * scene().decimation; }
};

// Builds a pool of `num_envs` envs of `scene`, env i's reset stream drawn from
// Rng::stream(seed, StreamFamily::kEngine, first_env + i). Empty: the Bullet WorldPool.
using PhysicsPoolFactory = std::function<std::unique_ptr<PhysicsPool>(
    SceneSpec scene, int num_envs, uint64_t seed, int first_env)>;

}  // namespace ogmp::engine
