#pragma once
// A unique temporary folder per test, removed at the end.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace ogmp::test {

struct ScratchDir {
  std::filesystem::path path;
  ScratchDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "ogmp-viewer-test-XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
};

}  // namespace ogmp::test
