#pragma once
// The MuJoCo peer of the engine: N mjData of one mjModel (an MJCF written from the same facts
// as a robot's URDF + TOML, bench/mujoco/<robot>.xml), stepped on the calling thread with the
// engine's own explicit PD (engine/pd_actuator.hpp) written to qfrc_applied every substep, the
// engine's ball drag written to xfrc_applied, at the engine's dt and decimation. Only what is
// needed to time MuJoCo against WorldPool on the same robot, targets and trajectory length.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/robot_model.hpp"
#include "engine/scene.hpp"

namespace ogmp::bench {

// What the loaded MJCF holds, for the consistency check against the RobotModel.
struct MujocoModelFacts {
  double robot_mass = 0;  // every body but the world and the object
  int num_joints = 0;     // hinge/slide joints (the free joints excluded)
  int num_geoms = 0;
  double timestep = 0;
  std::string version;  // mj_versionString()
};

class MujocoPool {
 public:
  // Loads `mjcf` and checks it against the scene: same actuated joint names (any order), same
  // limits, same robot mass (to 0.1%), same dt; throws ogmp::Error naming the MJCF and the
  // mismatch otherwise. The object, if the scene has one, must be a body named "ball".
  MujocoPool(const std::filesystem::path& mjcf, const engine::SceneSpec& scene, int num_envs);
  ~MujocoPool();
  MujocoPool(const MujocoPool&) = delete;
  MujocoPool& operator=(const MujocoPool&) = delete;

  // Every env at the engine's reset state: base link at (0, 0, spawn_height) facing +x, joints
  // at the default pose, the object at its default position, all at rest.
  void reset_all();
  // One control step of every env: `decimation` substeps of PD towards `targets` (N x J,
  // env-major: env i's J targets at targets + i J, in RobotModel joint order, already clamped).
  void step(const float* targets);

  double base_height(int env) const;  // z of the base-link origin
  int num_envs() const;
  const MujocoModelFacts& facts() const { return facts_; }

 private:
  struct Handles;
  const engine::SceneSpec& scene_;
  std::unique_ptr<Handles> h_;           // mjModel and one mjData per env (no MuJoCo header here)
  std::vector<int> qpos_adr_, dof_adr_;  // per RobotModel joint
  int ball_body_ = -1;
  MujocoModelFacts facts_;
};

// bench/mujoco/<robot>.xml of this checkout (next to assets/), whether or not it exists.
std::filesystem::path mujoco_model_path(const std::string& robot);

}  // namespace ogmp::bench
