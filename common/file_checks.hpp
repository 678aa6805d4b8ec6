#pragma once
// Checks made before a file is opened, so that a directory, a FIFO or a huge file given where a
// small regular file is expected gets a message saying what it is (instead of "not found",
// "truncated", a blocked read or a multi-gigabyte read into memory).
#include <cstdint>
#include <filesystem>
#include <string>

namespace ogmp {

// What a path is, in words: "a regular file", "a directory", "a FIFO (named pipe)", "a socket",
// "a character device", "a block device", "missing" (following symbolic links).
std::string file_kind(const std::filesystem::path& path);

// Throws ogmp::Error "<what> '<path>' is a directory, not a file" (or missing, a FIFO, ...)
// unless `path` is a regular file; then, if it holds more than `max_bytes`, "<what> '<path>'
// is N bytes, more than the M a <what> can be". Returns the size.
uint64_t require_regular_file(const std::filesystem::path& path, const std::string& what,
                              uint64_t max_bytes = UINT64_MAX);

}  // namespace ogmp
