// The checkpoint sweep: which files it evaluates (iter_N by --every, latest.ckpt only where its
// iteration is new), which row it calls best (hand-made rows), and that a file that does not
// read is named and left out rather than ending the sweep.
#include "app/checkpoint_sweep.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>

#include "app/run_config.hpp"
#include "app/run_directory.hpp"
#include "app/trainer.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

app::SweepRow row(long long iteration, double success, double falls) {
  app::SweepRow r;
  r.iteration = iteration;
  r.file = "iter_" + std::to_string(iteration) + ".ckpt";
  r.figures = {{"success_rate", success}, {"fall_rate", falls}, {"mean_return", 1.0}};
  return r;
}

}  // namespace

TEST_CASE("the sweep's best row: most success, then fewest falls, then the later iteration",
          "[app][sweep]") {
  app::SweepResult s;
  CHECK(s.best() == -1);
  s.rows = {row(100, 0.50, 0.10), row(200, 0.80, 0.09), row(300, 0.80, 0.05), row(400, 0.80, 0.05),
            row(500, 0.79, 0.00)};
  CHECK(s.best() == 3);  // 300 and 400 tie on both: the later one
  s.rows[3].figures["fall_rate"] = 0.06;
  CHECK(s.best() == 2);
  s.rows[0].figures["success_rate"] = 0.9;
  CHECK(s.best() == 0);
  // A task without a success metric: the highest mean return.
  app::SweepResult r;
  r.rows = {row(1, 0, 0), row(2, 0, 0)};
  for (auto& x : r.rows) x.figures = {{"mean_return", double(x.iteration == 1 ? 5 : 3)}};
  CHECK(r.best() == 0);
}

TEST_CASE("the sweep evaluates the kept checkpoints, names a damaged one and goes on",
          "[app][sweep][integration]") {
  const test::TempDir dir("sweep");
  const fs::path run = dir / "run";
  app::RunRequest req;
  req.task = "reach-avoid";
  req.iterations = "5";
  req.envs = "32";
  req.threads = "1";
  req.out = run.string();
  req.sets = {"train.checkpoint_every=2"};
  {
    app::Trainer trainer(app::plan_run(req));
    trainer.open_run_directory();
    trainer.train({});
  }
  // iter 2, 4 and 5 (the last); latest.ckpt is iteration 5's.
  std::vector<std::string> skipped;
  auto files = app::sweep_checkpoints(run, 1, skipped);
  REQUIRE(files.size() == 3);
  CHECK(files[0].iteration == 2);
  CHECK(files[2].iteration == 5);
  CHECK(files[2].file.filename() == "iter_000005.ckpt");  // not latest.ckpt again
  files = app::sweep_checkpoints(run, 2, skipped);
  REQUIRE(files.size() == 3);  // 2, 4, and latest.ckpt for 5
  CHECK(files[2].file.filename() == "latest.ckpt");
  CHECK(skipped.empty());
  CHECK_THROWS_WITH(app::sweep_checkpoints(run, 0, skipped), Contains("at least 1"));

  write_file_atomic(run / "checkpoints" / "iter_000004.ckpt", "not a checkpoint");
  const Config config = app::load_run_config(run);
  app::SweepRequest sweep;
  sweep.run_dir = run;
  sweep.eval.episodes = 8;
  sweep.eval.seed = 3;
  int calls = 0;
  std::vector<size_t> started, totals;
  const app::SweepResult s = app::run_checkpoint_sweep(
      config, sweep,
      [&](const app::SweepRow&, size_t, size_t total) {
        ++calls;
        totals.push_back(total);
        CHECK(started.size() == 1);  // announced before the first row
      },
      [&](size_t planned) { started.push_back(planned); });
  CHECK(calls == 2);
  // Listed once: iterations 2, 4 (which then fails to read) and 5.
  CHECK(started == std::vector<size_t>{3});
  CHECK(totals == std::vector<size_t>{3, 3});
  REQUIRE(s.rows.size() == 2);
  CHECK(s.rows[0].iteration == 2);
  CHECK(s.rows[1].iteration == 5);
  REQUIRE(s.skipped.size() == 1);
  CHECK_THAT(s.skipped[0], Contains("iter_000004.ckpt"));
  CHECK(s.rows[0].figures.contains("success_rate"));
  CHECK(s.rows[0].figures.contains("mean_length"));
  const nlohmann::json j = app::sweep_json(s);
  CHECK(j["checkpoints"].size() == 2);
  CHECK(j["best"]["iteration"] == s.rows[s.best()].iteration);
  const std::string csv = app::sweep_csv(s);
  CHECK(csv.rfind("iteration,checkpoint,success_rate,", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 3);
  CHECK_THAT(app::sweep_svg(s, "t"), Contains("<svg"));

  // Nothing left that reads: refused, naming the run and each file.
  for (const auto& f : fs::directory_iterator(run / "checkpoints"))
    write_file_atomic(f.path(), "x");
  CHECK_THROWS_WITH(app::run_checkpoint_sweep(config, sweep),
                    Contains("has no checkpoint to sweep") && Contains("latest.ckpt") &&
                        Contains("iter_000002.ckpt"));
}
