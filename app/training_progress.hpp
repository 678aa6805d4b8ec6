#pragma once
// What `ogmp train` prints per iteration: rate, return, length, success, learning rate, KL,
// where the time went and the time left.
#include <string>

#include "app/trainer.hpp"

namespace ogmp::app {

// "12m05s", or "3h07m" from an hour on.
std::string format_duration(double seconds);
// One line, without the newline; the ETA extrapolates the iterations trained so far.
std::string progress_line(const rl::EnvSpec& spec, const Trainer::Progress& progress);

}  // namespace ogmp::app
