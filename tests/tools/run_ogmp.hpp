#pragma once
// Runs the built `ogmp` command as a user would, for the CLI tests.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/committed_runs.hpp"
#include "tests/support/temp_dir.hpp"

namespace ogmp::test {

struct Result {
  int status;          // exit status, -1 if it did not exit (a crash)
  std::string output;  // stdout and stderr together
};

// Runs a shell command line (bash), stdout and stderr together.
inline Result run_shell(const std::string& command) {
  const std::string cmd = "bash -c '" + [&] {
    std::string q;
    for (char c : command) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q;
  }() + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof(buf), pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline Result run_ogmp(const std::string& args) {
  return run_shell(std::string(OGMP_BIN_DIR) + "/ogmp " + args);
}

// A JSON file a command wrote (the test fails if it is missing).
inline nlohmann::json read_json(const std::filesystem::path& file) {
  REQUIRE(std::filesystem::exists(file));
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// Runs `ogmp ARGS`, which must fail cleanly (a non-zero exit, not a crash) with every one of
// `parts` in its output: the bad-input tests' one pattern.
inline void check_fails_with(const std::string& args, const std::vector<std::string>& parts) {
  const Result r = run_ogmp(args);
  INFO("ogmp " << args << "\n" << r.output);
  CHECK(r.status > 0);
  for (const std::string& part : parts) CHECK_THAT(r.output, Catch::Matchers::Contains(part));
}

// A scratch run directory holding only the given metrics.csv, for the plot and compare tests.
inline std::filesystem::path fake_run(const std::string& name, const std::string& metrics_csv) {
  const std::filesystem::path dir = scratch(name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "metrics.csv") << metrics_csv;
  return dir;
}

}  // namespace ogmp::test
