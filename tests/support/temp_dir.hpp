// A directory of its own under the system's temp directory for one test process, removed when
// the process ends: ctest -j runs tests side by side, so no two may share a fixed /tmp name.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace ogmp::test {

class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "ogmp_test_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // A fresh path inside it (removed if it exists).
  std::filesystem::path operator/(const std::string& name) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::remove_all(p);
    return p;
  }

 private:
  std::filesystem::path path_;
};

// The test process's own directory, made on first use.
inline const TempDir& process_temp_dir() {
  static const TempDir dir;
  return dir;
}

// A fresh path in the process's own directory.
inline std::filesystem::path scratch(const std::string& name) { return process_temp_dir() / name; }

}  // namespace ogmp::test
