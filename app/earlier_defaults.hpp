#pragma once
// What a stored run configuration means by a key it does not hold. A run writes its whole resolved
// configuration, so a key missing from it was added, or had its default changed, after the run
// was recorded; for a key whose default changed, such a run ran with the earlier default, not the
// current one. Reading its config with the earlier value keeps every committed run, its resume
// and its evaluation on the physics and learner it was trained with.
#include "common/config.hpp"

namespace ogmp::app {

// Sets, in `resolved` (task defaults, not yet overlaid with the run's file), the earlier default of
// every changed key that `stored` (the run's own file) lacks and the task has.
void apply_earlier_defaults(const Config& stored, Config& resolved);

}  // namespace ogmp::app
