#pragma once
// Small file helpers used at the boundaries: asset lookup, atomic writes, checksums.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ogmp {

// The assets/ directory: $OGMP_ASSETS if set, else the one this build was configured with.
std::filesystem::path asset_dir();

// Reads a whole file; throws ogmp::Error naming it if it cannot be read.
std::string read_file(const std::filesystem::path& path);

// Writes to `path.tmp` then renames, so a reader never sees a half-written file.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// 64-bit FNV-1a: cheap, dependency-free integrity check for checkpoints.
uint64_t fnv1a64(const void* data, size_t size, uint64_t hash = 0xcbf29ce484222325ULL);

}  // namespace ogmp
