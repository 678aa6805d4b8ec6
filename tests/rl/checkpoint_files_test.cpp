// A run directory's checkpoint files: latest.ckpt replaced in one rename, a torn update leaves
// the old latest readable, and readers fall back to the newest intact iter_N.ckpt.
#include "rl/checkpoint_files.hpp"

#include <catch2/catch.hpp>
#include <fstream>

#include "common/files.hpp"
#include "rl/checkpoint.hpp"
#include "rl/policy.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

fs::path write_checkpoint(const fs::path& run, int iteration) {
  rl::Checkpoint ck;
  ck.put("iteration", std::to_string(iteration));
  const fs::path p = rl::iteration_checkpoint(run, iteration);
  ck.write(p);
  return p;
}

std::string iteration_in(const fs::path& p) {
  return rl::Checkpoint::read(p).get("iteration");
}

}  // namespace

TEST_CASE("latest.ckpt follows the newest checkpoint and survives a torn update",
          "[rl][checkpoint]") {
  test::TempDir run("ckpt_files");
  fs::create_directories(run / "checkpoints");
  CHECK(rl::iteration_checkpoint(run.path(), 50).filename() == "iter_000050.ckpt");
  rl::publish_latest(run.path(), write_checkpoint(run.path(), 50));
  CHECK(iteration_in(run / "checkpoints/latest.ckpt") == "50");
  // A kill between making the new link and the rename leaves latest.ckpt.tmp behind: the old
  // latest is untouched, and the next publish replaces both.
  fs::copy_file(run / "checkpoints/iter_000050.ckpt", run / "checkpoints/latest.ckpt.tmp");
  rl::publish_latest(run.path(), write_checkpoint(run.path(), 100));
  CHECK(iteration_in(run / "checkpoints/latest.ckpt") == "100");
  CHECK_FALSE(fs::exists(run / "checkpoints/latest.ckpt.tmp"));
  std::string warning;
  CHECK(rl::find_intact_checkpoint(run.path(), &warning) == run / "checkpoints/latest.ckpt");
  CHECK(warning.empty());
}

TEST_CASE("a damaged or missing latest.ckpt falls back to the newest intact iter_N.ckpt",
          "[rl][checkpoint]") {
  test::TempDir run("ckpt_fallback");
  fs::create_directories(run / "checkpoints");
  CHECK_FALSE(rl::find_intact_checkpoint(run.path()).has_value());
  CHECK_THROWS_WITH(rl::latest_checkpoint(run.path()), Contains("no intact checkpoint"));
  write_checkpoint(run.path(), 50);
  write_checkpoint(run.path(), 100);
  const fs::path newest = write_checkpoint(run.path(), 150);
  rl::publish_latest(run.path(), newest);
  // latest (and with it iter 150, the same file) truncated, as a full disk would leave a copy.
  const std::string bytes = read_file(newest);
  fs::remove(run / "checkpoints/latest.ckpt");
  {
    std::ofstream(run / "checkpoints/latest.ckpt", std::ios::binary)
        << bytes.substr(0, bytes.size() / 2);
  }
  { std::ofstream(newest, std::ios::binary) << bytes.substr(0, 10); }
  { std::ofstream(run / "checkpoints/iter_junk.ckpt") << "x"; }
  std::string warning;
  const auto found = rl::find_intact_checkpoint(run.path(), &warning);
  REQUIRE(found.has_value());
  CHECK(found->filename() == "iter_000100.ckpt");
  CHECK_THAT(warning,
             Contains("latest.ckpt") && Contains("truncated") && Contains("iter_000100.ckpt"));
  fs::remove(run / "checkpoints/latest.ckpt");
  warning.clear();
  CHECK(rl::find_intact_checkpoint(run.path(), &warning)->filename() == "iter_000100.ckpt");
  CHECK_THAT(warning, Contains("missing"));
  CHECK(rl::latest_checkpoint(run.path()).filename() == "iter_000100.ckpt");
}

TEST_CASE("damaged checkpoints are listed newest first with why, intact ones left out",
          "[rl][checkpoint]") {
  test::TempDir run("ckpt_damaged");
  fs::create_directories(run / "checkpoints");
  CHECK(rl::damaged_checkpoints(run.path()).empty());  // stopped before the first checkpoint
  write_checkpoint(run.path(), 50);
  const fs::path newest = write_checkpoint(run.path(), 100);
  rl::publish_latest(run.path(), newest);
  CHECK(rl::damaged_checkpoints(run.path()).empty());  // every file intact
  const std::string bytes = read_file(newest);
  fs::remove(run / "checkpoints/latest.ckpt");
  { std::ofstream(run / "checkpoints/latest.ckpt", std::ios::binary) << bytes.substr(0, 20); }
  { std::ofstream(run / "checkpoints/iter_000050.ckpt", std::ios::binary) << "not one"; }
  { std::ofstream(run / "checkpoints/notes.txt") << "not a checkpoint name"; }
  const std::vector<std::string> damaged = rl::damaged_checkpoints(run.path());
  REQUIRE(damaged.size() == 2);  // iter 100 still reads
  CHECK_THAT(damaged[0], Contains("latest.ckpt: "));
  CHECK_THAT(damaged[1], Contains("iter_000050.ckpt: "));
}
