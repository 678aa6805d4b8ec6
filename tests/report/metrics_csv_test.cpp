// metrics.csv read back as columns, with bad files named by file and line.
#include "report/metrics_csv.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "common/files.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

TEST_CASE("metrics.csv reads back as named columns", "[report][metrics_csv]") {
  const fs::path file = test::scratch("metrics.csv");
  write_file_atomic(file,
                    "iteration,env_steps,mean_return,episode/success,reward/"
                    "goal\n1,100,0.5,0.25,1\n2,200,1.5,0.75,2\n");
  const report::MetricColumns m = report::read_metrics_csv(file);
  CHECK(m.names == std::vector<std::string>{"iteration", "env_steps", "mean_return",
                                            "episode/success", "reward/goal"});
  CHECK(m.at("env_steps") == std::vector<double>{100, 200});
  CHECK(m.at("episode/success") == std::vector<double>{0.25, 0.75});
  CHECK_FALSE(m.has("mean_length"));
  CHECK(report::default_metric_columns(m) ==
        std::vector<std::string>{"mean_return", "episode/success"});
}

TEST_CASE("a bad metrics.csv is named with its line", "[report][metrics_csv][bad_input]") {
  const fs::path file = test::scratch("bad.csv");
  CHECK_THROWS_WITH(report::read_metrics_csv(file), Contains("no metrics file"));
  write_file_atomic(file, "");
  CHECK_THROWS_WITH(report::read_metrics_csv(file), Contains("is empty: no header"));
  write_file_atomic(file, "iteration,mean_return\n1,2\n2,oops\n");
  CHECK_THROWS_WITH(report::read_metrics_csv(file),
                    Contains(":3: 'oops' in column 'mean_return' is not a number"));
  write_file_atomic(file, "iteration,mean_return\n1\n");
  CHECK_THROWS_WITH(report::read_metrics_csv(file),
                    Contains(":2: 1 values, the header has 2 columns"));
  write_file_atomic(file, "iteration,mean_return\n1,2,3\n");
  CHECK_THROWS_WITH(report::read_metrics_csv(file),
                    Contains(":2: more values than the header's 2 columns"));
}

TEST_CASE("a run's metrics must have the x axis' column", "[report][metrics_csv][bad_input]") {
  const fs::path run = test::scratch("run");
  fs::create_directories(run);
  write_file_atomic(run / "metrics.csv", "iteration,mean_return\n1,2\n");
  CHECK(report::read_run_metrics(run.string(), "iteration", "plot").at("mean_return") ==
        std::vector<double>{2});
  CHECK_THROWS_WITH(report::read_run_metrics(run.string(), "env_steps", "plot"),
                    Contains("plot: ") && Contains("has no column 'env_steps' for --x"));
  CHECK_THROWS_WITH(report::read_run_metrics((run / "missing").string(), "iteration", "compare"),
                    Contains("compare: ") && Contains("is not a run directory"));
}
