#pragma once
// Whether one env's exported state is physically plausible: every coordinate of base and object
// within the scene's position bound, speeds within its speed bounds, no NaN. Shared by every
// physics pool, so that Bullet and MuJoCo call the same env unstable.
#include "engine/pool_state.hpp"
#include "engine/scene.hpp"

namespace ogmp::engine {

bool within_state_bounds(const PoolState& state, const SceneSpec& scene, int env);

}  // namespace ogmp::engine
