#pragma once
// A joint's period-two chatter, from its velocity after each physics substep: when two
// consecutive velocity changes have opposite signs, the smaller of the two (rad/s), else 0. A
// smooth motion, even a fast one, scores about 0; explicit PD past its period-two bound
// (engine/pd_stability.hpp), whose velocity flips sign every substep, scores its amplitude.
#include <algorithm>
#include <cmath>

namespace ogmp::engine {

struct ChatterTrace {
  float velocity = 0;  // after the previous substep
  float change = 0;    // the previous substep's velocity change
};

// Advances the trace by one substep's velocity and returns that substep's zigzag.
inline float chatter_step(float velocity, ChatterTrace& t) {
  const float change = velocity - t.velocity;
  const float zigzag =
      change * t.change < 0 ? std::min(std::abs(change), std::abs(t.change)) : 0.0f;
  t.velocity = velocity;
  t.change = change;
  return zigzag;
}

}  // namespace ogmp::engine
