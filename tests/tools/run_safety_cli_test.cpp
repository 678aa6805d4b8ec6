// A training run under the things that go wrong: SIGTERM mid-run, a second process on the same
// run directory, a kill before the first checkpoint, every checkpoint damaged, a full disk, and a
// checkpoint of another run.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <thread>

#include "tests/support/temp_dir.hpp"
#include "tests/tools/run_ogmp.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::test::check_fails_with;
using ogmp::test::run_ogmp;
using ogmp::test::TempDir;

namespace {

int metrics_rows(const fs::path& run) {
  std::ifstream in(run / "metrics.csv");
  int rows = -1;
  for (std::string line; std::getline(in, line);) rows += !line.empty();
  return rows;
}

// Starts `ogmp train` in the background with its output in `log`; returns its pid.
pid_t spawn_train(const std::string& args, const fs::path& log) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string cmd = "exec " + std::string(OGMP_BIN_DIR) + "/ogmp train " + args + " > " +
                            log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

bool wait_for(const std::function<bool()>& ready, int seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("SIGTERM checkpoints the current iteration, and a second trainer is refused meanwhile",
          "[tools][integration]") {
  TempDir dir("sigterm");
  const fs::path run = dir / "run";
  const pid_t pid = spawn_train(
      "--task reach-avoid --iterations 100000 --threads 1 --no-eval --set "
      "train.checkpoint_every=100000 --out " +
          run.string(),
      dir / "log.txt");
  REQUIRE(wait_for([&] { return metrics_rows(run) >= 2; }, 120));
  check_fails_with("train --resume " + run.string() + " --iterations 5",
                   {"is in use", "holds its lock", std::to_string(pid)});
  REQUIRE(kill(pid, SIGTERM) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) != 0);
  const std::string log = slurp(dir / "log.txt");
  INFO(log);
  CHECK_THAT(log, Contains("terminated (SIGTERM) after iteration") &&
                      Contains("--resume " + run.string()));
  const int rows = metrics_rows(run);
  CHECK(fs::exists(run / "checkpoints" / "latest.ckpt"));
  // It resumes where it stopped: no row is dropped, the next is written.
  const auto r = run_ogmp("train --resume " + run.string() + " --iterations " +
                          std::to_string(rows + 1) + " --threads 1 --no-eval");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_THAT(r.output,
             Contains("Resuming " + run.string() + " at iteration " + std::to_string(rows)));
  CHECK(metrics_rows(run) == rows + 1);
}

TEST_CASE("a run killed before its first checkpoint starts again on --resume",
          "[tools][integration]") {
  TempDir dir("no_ckpt");
  const fs::path run = dir / "run";
  REQUIRE(run_ogmp("train --task reach-avoid --iterations 2 --threads 1 --no-eval --out " +
                   run.string())
              .status == 0);
  fs::remove_all(run / "checkpoints");  // as if killed before iteration 1 ended
  fs::create_directories(run / "checkpoints");
  const auto r =
      run_ogmp("train --resume " + run.string() + " --iterations 2 --threads 1 --no-eval");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Contains("no checkpoint yet"));
  CHECK(metrics_rows(run) == 2);
  CHECK(fs::exists(run / "checkpoints" / "latest.ckpt"));
}

TEST_CASE("a run whose checkpoints are all damaged is not started again on --resume",
          "[tools][integration]") {
  TempDir dir("damaged_ckpt");
  const fs::path run = dir / "run";
  REQUIRE(run_ogmp("train --task reach-avoid --iterations 2 --threads 1 --no-eval --out " +
                   run.string())
              .status == 0);
  // Every checkpoint cut short, as a copy onto a full disk would leave them.
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(run / "checkpoints")) files.push_back(e.path());
  for (const fs::path& p : files) {
    fs::remove(p);
    std::ofstream(p, std::ios::binary) << "OGMP";
  }
  const std::string before = [&] {
    std::ifstream in(run / "metrics.csv");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  check_fails_with("train --resume " + run.string() + " --iterations 3 --threads 1 --no-eval",
                   {"none of its", "is intact", "latest.ckpt", "remove that directory"});
  // Nothing was overwritten: the rows and the damaged files are as they were.
  std::ifstream in(run / "metrics.csv");
  CHECK(std::string(std::istreambuf_iterator<char>(in), {}) == before);
  CHECK(metrics_rows(run) == 2);
  for (const fs::path& p : files) CHECK(fs::file_size(p) == 4);
}

TEST_CASE("a checkpoint of another run is not resumed", "[tools][integration]") {
  TempDir dir("other_ckpt");
  const fs::path a = dir / "a", b = dir / "b";
  REQUIRE(run_ogmp("train --task reach-avoid --iterations 1 --threads 1 --no-eval --seed 1 --out " +
                   a.string())
              .status == 0);
  REQUIRE(run_ogmp("train --task reach-avoid --iterations 1 --threads 1 --no-eval --seed 2 --out " +
                   b.string())
              .status == 0);
  fs::copy_file(b / "checkpoints/latest.ckpt", a / "checkpoints/latest.ckpt",
                fs::copy_options::overwrite_existing);
  check_fails_with("train --resume " + a.string() + " --iterations 2",
                   {"another configuration", "--init-from"});
}

TEST_CASE("a full disk stops training with the reason", "[tools][integration]") {
  TempDir dir("full_disk");
  const fs::path run = dir / "run";
  // A 64 KiB file size limit (SIGXFSZ ignored, so the write fails with EFBIG as on a full disk).
  const auto r =
      ogmp::test::run_shell("trap '' XFSZ; ulimit -f 64; exec " + std::string(OGMP_BIN_DIR) +
                            "/ogmp train --task reach-avoid --iterations 300 --threads 1 --no-eval "
                            "--set train.checkpoint_every=1 --out " +
                            run.string());
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Contains("ogmp: error: cannot write") && Contains("File too large"));
}
