#pragma once
// The learning curves of one run: return, episode metrics, length and reward terms against the
// iteration, from its metrics.csv.
#include <filesystem>

namespace ogmp::report {

// Writes learning_curves.svg next to metrics.csv.
void write_learning_curves(const std::filesystem::path& run_dir);

}  // namespace ogmp::report
