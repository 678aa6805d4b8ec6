#pragma once
// `ogmp bench mujoco --robot R [--envs N] [--steps S] [--rounds K] [--wobble W]
//   [--solver-iterations I] [--contact-threshold M] [--json FILE]`:
// Bullet (a WorldPool on 1 thread) against MuJoCo 2.2 (Debian's libmujoco-dev) stepping an
// equivalent model of the same robot, bench/mujoco/<robot>.xml, in the same run: same envs,
// same dt and decimation, the same explicit PD computed by us every substep (the engine's
// pd_torque, written to MuJoCo's qfrc_applied), the same targets (the default pose, as
// `ogmp bench engine`, plus W N(0, 1) per joint and step if --wobble W > 0, the wobble of
// `ogmp bench task`), the same soccer ball. Reports each
// engine's us per substep per env and ours / MuJoCo (target <= 1.2; HECTOR 1.0). The phases
// alternate for
// --rounds rounds; the fastest round of each counts.
//
// A comparison is only meaningful if both robots stand: a separate 10 s run of 8 envs under
// the same PD and wobble records each engine's lowest base height, reported beside the timing.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace ogmp::bench {

// `ogmp bench mujoco`: MuJoCo's us per substep per env against a 1-thread WorldPool on the
// same robot, targets and trajectory. Without MuJoCo (or without an MJCF for the robot) the
// JSON holds "skipped": the reason, and nothing is measured.
struct MujocoBenchOptions {
  std::string robot = "berkeley_humanoid";
  int envs = 64, steps = 50, rounds = 3;
  // rad: targets = default pose + wobble N(0, 1) per joint and step (the wobble of `ogmp bench
  // task`); 0 = the default pose held, as `ogmp bench engine` (under the TOML's gains the
  // Berkeley Humanoid falls within 10 s from 0.02 rad on, in both engines).
  float wobble = 0.0f;
  // Bullet-only physics levers, to time what they buy (both change the physics, so training
  // keeps the defaults): PGS iterations, and the contact processing threshold of the robot's
  // colliders (m; unset: Bullet's default, every manifold point is solved).
  int solver_iterations = 0;  // 0: the scene's (SceneSpec, 10)
  std::optional<double> contact_threshold;
  std::string contact_solver = "bullet";  // env.contact_solver: "bullet" | "ogmp"
  bool contact_reduction = false;         // env.contact_reduction (ogmp solver only)
  float warm_start = 0.0f;  // SharedSolverOptions::warm_start (ogmp solver only; 0 = off)
};
nlohmann::json run_mujoco_bench(const MujocoBenchOptions& o);
void print_mujoco_bench(const nlohmann::json& j);

}  // namespace ogmp::bench
