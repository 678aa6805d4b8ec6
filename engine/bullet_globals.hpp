#pragma once
// Bullet's process-wide state (docs/performance.md, "Bullet's global state"): the material-combine
// callbacks are globals read on every contact, so they are set here once, before any worker thread
// steps a world, and never per world or per thread. Nothing else global is touched: no contact
// callbacks, no debug drawer (debugDrawWorld writes gDisableDeactivation), sleeping is disabled
// per body instead, and every world keeps the default EPA penetration solver.
namespace ogmp::engine {

// Idempotent and thread-safe (std::call_once); every WorldPool constructor calls it.
void configure_bullet_globals();

}  // namespace ogmp::engine
