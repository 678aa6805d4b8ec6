#pragma once
// A run directory's checkpoints on disk: checkpoints/iter_NNNNNN.ckpt written atomically, and
// checkpoints/latest.ckpt made to point at the newest one by an atomic rename, so that a kill or
// a full disk at any moment leaves either the old or the new latest, never a torn file. Readers
// fall back to the newest intact iter_N.ckpt when latest.ckpt is missing or damaged.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ogmp::rl {

// The checkpoint file of an iteration inside a run directory.
std::filesystem::path iteration_checkpoint(const std::filesystem::path& run_dir, int iteration);

// Makes checkpoints/latest.ckpt the same file as `checkpoint` (a hard link, or a copy where the
// file system has none), replacing the old one in one rename.
void publish_latest(const std::filesystem::path& run_dir, const std::filesystem::path& checkpoint);

// The run's newest intact checkpoint: latest.ckpt if it reads and checks, else the iter_N.ckpt
// of the highest N that does (`warning`, if given, then says why latest.ckpt was passed over).
// std::nullopt when the run has no intact checkpoint at all.
std::optional<std::filesystem::path> find_intact_checkpoint(const std::filesystem::path& run_dir,
                                                            std::string* warning = nullptr);

// The run's iter_N.ckpt files as (N, path), lowest N first (read or not).
std::vector<std::pair<long long, std::filesystem::path>> iteration_checkpoints(
    const std::filesystem::path& run_dir);

// The training iteration a checkpoint was written after (its counters section). Throws
// ogmp::Error naming the file if it does not read.
long long checkpoint_iteration(const std::filesystem::path& checkpoint);

// Every checkpoint file of the run (latest.ckpt and the iter_N.ckpt) that does not read and
// check, each as "name: why", newest first. With no intact checkpoint, an empty list means the
// run was stopped before its first one; a non-empty list means its training exists but is
// damaged, which a resume must not paper over by starting again.
std::vector<std::string> damaged_checkpoints(const std::filesystem::path& run_dir);

}  // namespace ogmp::rl
