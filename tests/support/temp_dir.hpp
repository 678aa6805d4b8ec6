#pragma once
// A fresh, unique directory under the system's temp directory, removed when the object goes:
// tests run side by side (ctest -j), so no two may share a fixed path.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace ogmp::test {

class TempDir {
 public:
  explicit TempDir(const std::string& tag = "test") {
    std::string tmpl =
        (std::filesystem::temp_directory_path() / ("ogmp_" + tag + "_XXXXXX")).string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The test process's own directory, made on first use and removed when the process ends.
inline const TempDir& process_temp_dir() {
  static const TempDir dir("test");
  return dir;
}

// A fresh path in the process's own directory (removed if an earlier section left it).
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path p = process_temp_dir() / name;
  std::filesystem::remove_all(p);
  return p;
}

// A fresh, unique directory in the process's own directory (removed with it when the process
// ends), for tests that make several.
inline std::filesystem::path fresh_dir(const std::string& tag) {
  std::string tmpl = (process_temp_dir() / (tag + "_XXXXXX")).string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  return tmpl;
}

}  // namespace ogmp::test
