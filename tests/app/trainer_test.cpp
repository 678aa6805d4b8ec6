// The training loop: checkpoints at the cadence and at the end, one metrics row and one
// callback per iteration, and a resume that continues where the last checkpoint left off.
#include "app/trainer.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <vector>

#include "app/training_progress.hpp"
#include "common/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

app::RunRequest small_run(const fs::path& dir, const std::string& iterations) {
  app::RunRequest r;
  r.task = "reach-avoid";
  r.out = dir.string();
  r.envs = "16";
  r.threads = "1";
  r.iterations = iterations;
  r.sets = {"train.checkpoint_every=2"};
  return r;
}

size_t rows_of(const fs::path& file) {
  std::ifstream in(file);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n - 1;  // the header
}

}  // namespace

TEST_CASE("checkpoints are due every N iterations and at the last one", "[app][trainer]") {
  CHECK(app::checkpoint_due(2, 2, 5));
  CHECK_FALSE(app::checkpoint_due(3, 2, 5));
  CHECK(app::checkpoint_due(5, 2, 5));
}

TEST_CASE("durations print as minutes and seconds, from an hour on as hours and minutes",
          "[app][trainer]") {
  CHECK(app::format_duration(59.6) == "1m00s");
  CHECK(app::format_duration(-3) == "0m00s");
  CHECK(app::format_duration(3725) == "1h02m");
}

TEST_CASE("the trainer logs and checkpoints every iteration it trains, and a resume continues",
          "[app][trainer][integration]") {
  const fs::path dir = test::scratch("trained");
  std::vector<int> seen;
  {
    app::Trainer trainer(app::plan_run(small_run(dir, "3")));
    CHECK_FALSE(fs::exists(dir));  // nothing written before open_run_directory
    CHECK_THROWS_WITH(trainer.train({}), Contains("open_run_directory() first"));
    CHECK(trainer.open_run_directory() == 0);
    const app::Trainer::Summary done = trainer.train([&](const app::Trainer::Progress& p) {
      seen.push_back(p.log.iteration);
      CHECK(p.first_iteration == 0);
      CHECK(p.iterations == 3);
      CHECK_FALSE(app::progress_line(trainer.spec(), p).empty());
    });
    CHECK(done.iterations_trained == 3);
    CHECK(done.env_steps == trainer.env_steps());
  }
  CHECK(seen == std::vector<int>{1, 2, 3});
  CHECK(rows_of(dir / "metrics.csv") == 3);
  CHECK(fs::exists(dir / "checkpoints" / "iter_000002.ckpt"));
  CHECK_FALSE(fs::exists(dir / "checkpoints" / "iter_000001.ckpt"));
  CHECK(fs::exists(dir / "checkpoints" / "iter_000003.ckpt"));
  CHECK(fs::exists(dir / "checkpoints" / "latest.ckpt"));

  app::RunRequest resume;
  resume.task = "reach-avoid";
  resume.resume = dir.string();
  resume.iterations = "4";
  app::Trainer more(app::plan_run(resume));
  CHECK(more.iteration() == 3);
  CHECK(more.open_run_directory() == 0);
  CHECK(more.train({}).iterations_trained == 1);
  CHECK(rows_of(dir / "metrics.csv") == 4);
  CHECK(fs::exists(dir / "checkpoints" / "iter_000004.ckpt"));

  SECTION("an init-from must be below the iterations asked for") {
    app::RunRequest init;
    init.task = "reach-avoid";
    init.init_from = dir.string();
    init.out = test::scratch("from_trained").string();
    init.iterations = "4";
    CHECK_THROWS_WITH(app::Trainer(app::plan_run(init)), Contains("at iteration 4 already"));
  }
}
