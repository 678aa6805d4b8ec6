#pragma once
// One exception type for every input boundary (files, configs, CLI, URDF, checkpoints).
// The message must name the file or key, the element, and what was expected; the CLI prints
// it verbatim and exits non-zero.
#include <stdexcept>
#include <string>

namespace ogmp {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ogmp
