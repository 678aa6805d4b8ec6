#pragma once
// Whether a robot's explicit PD is numerically stable at the physics step.
//
// Each substep applies tau = Kp (q* - q) - Kd qdot from the state at its start, then Bullet
// integrates with semi-implicit Euler (velocity first, then position from the new velocity).
// Linearised about a pose, with gravity, contacts and limits left out, one substep maps
// (x, v) to v' = v - dt M^-1 (Kp x + Kd v), x' = x + dt v'. An eigenvalue mu of that map
// satisfies (mu - 1)^2 x = -M^-1 (mu dt^2 Kp + (mu - 1) dt Kd) x, so mu = -1 (a period-two
// oscillation: the velocity flips sign every substep) exactly when M^-1 (Kp dt^2 + 2 Kd dt) has
// the eigenvalue 4. Past that the joints of its mode chatter at half the physics rate, bounded
// only by their effort limits. For one joint of inertia I it is (kp dt^2 + 2 kd dt) / I < 4.
//
// Damping here is the PD's Kd plus the motor's dynamic friction and the URDF's joint damping
// (all explicit and linear in qdot). The static friction's fs tanh(qdot / 0.1) is left out: its
// slope near rest (10 fs) only bounds oscillations smaller than about 0.1 rad/s.
#include <string>
#include <vector>

#include "engine/scene.hpp"

namespace ogmp::engine {

struct PdStability {
  // Largest eigenvalue of M^-1 (Kp dt^2 + 2 Kd dt) over the actuated joints: below 4 the PD is
  // stable at this step and pose, at 4 and above a mode chatters.
  double lambda = 0;
  std::vector<std::string> joints;  // the robot's actuated joints
  // Per joint, its share of the worst mode (squared components of the mode scaled by the
  // gains, summing to 1): which joints chatter together.
  std::vector<double> mode_share;
  // Per joint, its own term (kp dt^2 + 2 kd dt) (M^-1)_jj: what it would be with every other
  // joint's gains at zero (0 for a joint without gains).
  std::vector<double> joint_lambda;
};

// The robot of `scene` at its default pose, spawned upright at its spawn height, at the
// scene's physics_dt. `fixed_base`: the base pinned (a stance foot holds the robot between the
// two); otherwise it floats free (a robot in flight, or a swing leg's view of a light pelvis).
PdStability explicit_pd_stability(const SceneSpec& scene, bool fixed_base);

}  // namespace ogmp::engine
